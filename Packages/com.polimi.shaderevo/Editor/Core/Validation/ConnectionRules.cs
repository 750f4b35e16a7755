#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Whether an edge may be added, by the rules Unity applies when a user drags one: output to
    /// input of another node, visible slots, compatible types, no cycle, stages that agree, and a
    /// block the active target uses. (An existing edge into the input is replaced, so it does not count.)
    /// </summary>
    public static class ConnectionRules
    {
        /// <summary>Null when <paramref name="output"/> may feed <paramref name="input"/>; otherwise why not.</summary>
        public static string? WhyNot(GraphDocument document, GraphSlot output, GraphSlot input)
        {
            if (output.Direction != SlotDirection.Output) return $"{output} is an input slot";
            if (input.Direction != SlotDirection.Input) return $"{input} is an output slot";
            if (ReferenceEquals(output.Node, input.Node)) return "a node cannot feed itself";
            if (output.Hidden || input.Hidden) return "hidden slots take no edges";
            var context = new ValidationContext(document, NodeCatalog.Empty);
            var inputType = SlotTypes.ValueTypeOf(input.TypeName);
            if (inputType == SlotValueType.PropertyConnectionState)
            {
                if (output.Node.Kind != NodeKind.Property) return $"{input} only takes a property node's output";
            }
            else
            {
                var outputType = TypeResolution.OutputType(context, output);
                if (!SlotTypes.Accepts(inputType, outputType)) return $"{input} ({inputType}) cannot accept {outputType}";
            }
            if (document.Reaches(input.Node.Id, output.Node.Id)) return "the edge would close a cycle";
            var upstream = Upstream(context, output);
            var downstream = Downstream(context, input);
            if ((upstream & downstream) == StageCapability.None)
                return $"{output} works in the {Name(upstream)} stage but {input} feeds the {Name(downstream)} stage";
            if (input.Node.Kind == NodeKind.Block && BlockDescriptors.IsUsed(document, input.Node.BlockDescriptor ?? "") == false)
                return $"the active targets do not use the block {input.Node.BlockDescriptor}";
            return null;
        }

        /// <summary>Whether <paramref name="output"/> may feed <paramref name="input"/>.</summary>
        public static bool CanConnect(GraphDocument document, GraphSlot output, GraphSlot input) => WhyNot(document, output, input) == null;

        /// <summary>The stages every slot upstream of <paramref name="output"/> (itself included) can run in.</summary>
        public static StageCapability Upstream(ValidationContext context, GraphSlot output)
        {
            var result = StageCapability.All;
            foreach (var slot in context.SlotsUpstreamOf(output))
                if (slot.Stage != StageCapability.None) result &= slot.Stage;
            return result;
        }

        /// <summary>The stages everything downstream of <paramref name="input"/> (itself included) needs: vertex and/or fragment.</summary>
        public static StageCapability Downstream(ValidationContext context, GraphSlot input)
        {
            var result = StageCapability.All;
            var seen = new HashSet<string>(StringComparer.Ordinal);
            var pending = new Stack<GraphSlot>();
            pending.Push(input);
            var document = context.Document;
            while (pending.Count > 0)
            {
                var slot = pending.Pop();
                if (slot.Stage != StageCapability.None) result &= slot.Stage;
                if (slot.Node.Kind == NodeKind.Block || slot.Node.Kind == NodeKind.Master)
                {
                    foreach (var block in document.OutputBlocks)
                        if (ReferenceEquals(block.Slot, slot)) result &= block.Stage == ShaderStage.Vertex ? StageCapability.Vertex : StageCapability.Fragment;
                    continue;
                }
                if (slot.Direction == SlotDirection.Output)
                {
                    foreach (var edge in document.EdgesFrom(slot.Reference))
                        if (document.FindSlot(edge.Input) is GraphSlot to) pending.Push(to);
                }
                else if (seen.Add(slot.Node.Id))
                {
                    foreach (var outputSlot in slot.Node.Slots)
                        if (outputSlot.Direction == SlotDirection.Output) pending.Push(outputSlot);
                }
            }
            return result;
        }

        private static string Name(StageCapability stage) => stage == StageCapability.Vertex ? "vertex" : stage == StageCapability.Fragment ? "fragment" : "no";
    }
}
