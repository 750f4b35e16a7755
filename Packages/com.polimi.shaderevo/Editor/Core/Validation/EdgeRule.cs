#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Each edge goes from an output slot to an input slot of another node, between visible slots
    /// of compatible types (Unity flags the rest "cannot accept input of type").
    /// </summary>
    public sealed class EdgeRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            var document = context.Document;
            foreach (var edge in document.Edges)
            {
                var from = document.FindSlot(edge.Output);
                var to = document.FindSlot(edge.Input);
                if (from == null || to == null) continue; // reported by DocumentIntegrityRule
                if (from.Direction != SlotDirection.Output)
                    problems.Add(Error(to.Node.Id, $"the edge {Describe(edge, from, to)} starts at {from}, which is an input slot"));
                if (to.Direction != SlotDirection.Input)
                    problems.Add(Error(to.Node.Id, $"the edge {Describe(edge, from, to)} ends at {to}, which is an output slot"));
                if (from.Direction != SlotDirection.Output || to.Direction != SlotDirection.Input) continue;
                if (edge.Output.NodeId == edge.Input.NodeId)
                    problems.Add(Error(to.Node.Id, $"the edge {Describe(edge, from, to)} connects a node to itself"));
                if (from.Hidden || to.Hidden)
                    problems.Add(Error(to.Node.Id, $"the edge {Describe(edge, from, to)} uses a hidden slot"));
                var inputType = SlotTypes.ValueTypeOf(to.TypeName);
                if (inputType == SlotValueType.PropertyConnectionState)
                {
                    if (from.Node.Kind != NodeKind.Property)
                        problems.Add(Error(to.Node.Id, $"{to} only takes a property node's output, but the edge {Describe(edge, from, to)} comes from a {from.Node.ShortTypeName}"));
                    continue;
                }
                var outputType = TypeResolution.OutputType(context, from);
                if (!SlotTypes.Accepts(inputType, outputType))
                    problems.Add(Error(to.Node.Id, $"{to} ({inputType}) cannot accept input of type {outputType} from {from}"));
            }
        }

        private static string Describe(GraphEdge edge, GraphSlot from, GraphSlot to) => $"{from} -> {to}";

        private static GraphDiagnostic Error(string id, string message) => new GraphDiagnostic(DiagnosticSeverity.Error, id, message);
    }
}
