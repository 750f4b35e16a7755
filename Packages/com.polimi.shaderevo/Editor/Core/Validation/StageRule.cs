#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// A chain that contains a fragment-only slot (derivatives, texture samples, shapes) never reaches
    /// a vertex block, and a vertex-only chain never reaches a fragment block.
    /// </summary>
    public sealed class StageRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            foreach (var block in context.Document.OutputBlocks)
            {
                var need = block.Stage == ShaderStage.Vertex ? StageCapability.Vertex : StageCapability.Fragment;
                var conflict = FindConflict(context, block.Slot, need);
                if (conflict != null)
                    problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, conflict.Node.Id,
                        $"{conflict} works only in the {(need == StageCapability.Vertex ? "fragment" : "vertex")} stage, but its chain feeds the {block.Stage.ToString().ToLowerInvariant()} block {block.Name}"));
            }
        }

        /// <summary>The first slot upstream of <paramref name="start"/> that cannot run in <paramref name="need"/>, or null.</summary>
        private static GraphSlot? FindConflict(ValidationContext context, GraphSlot start, StageCapability need)
        {
            var document = context.Document;
            var seen = new HashSet<string>();
            var pending = new Stack<GraphSlot>();
            pending.Push(start);
            while (pending.Count > 0)
            {
                var slot = pending.Pop();
                if (slot.Stage != StageCapability.None && (slot.Stage & need) == 0) return slot;
                if (slot.Direction == SlotDirection.Input)
                {
                    foreach (var edge in context.EdgesInto(slot.Reference))
                    {
                        var from = document.FindSlot(edge.Output);
                        if (from != null) pending.Push(from);
                    }
                }
                else if (seen.Add(slot.Node.Id))
                {
                    foreach (var input in slot.Node.Slots)
                        if (input.Direction == SlotDirection.Input) pending.Push(input);
                }
            }
            return null;
        }
    }
}
