#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>An input slot takes at most one edge.</summary>
    public sealed class SingleEdgePerInputRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            var seen = new HashSet<SlotReference>();
            foreach (var edge in context.Document.Edges)
            {
                if (seen.Add(edge.Input)) continue;
                var slot = context.Document.FindSlot(edge.Input);
                problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, edge.Input.NodeId,
                    $"{(slot != null ? slot.ToString() : "input slot " + edge.Input.SlotId)} has {context.EdgesInto(edge.Input).Count} edges; an input takes one"));
            }
        }
    }
}
