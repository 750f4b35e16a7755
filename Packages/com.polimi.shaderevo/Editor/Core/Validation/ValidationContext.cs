#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>A document being validated, with the catalog and the edge indexes the rules share.</summary>
    public sealed class ValidationContext
    {
        private readonly Dictionary<SlotReference, List<GraphEdge>> into = new Dictionary<SlotReference, List<GraphEdge>>();
        private readonly Dictionary<string, List<GraphEdge>> intoNode = new Dictionary<string, List<GraphEdge>>();

        /// <summary>Indexes <paramref name="document"/>'s edges.</summary>
        public ValidationContext(GraphDocument document, NodeCatalog catalog)
        {
            Document = document;
            Catalog = catalog;
            foreach (var edge in document.Edges)
            {
                Add(into, edge.Input, edge);
                Add(intoNode, edge.Input.NodeId, edge);
            }
        }

        /// <summary>The document.</summary>
        public GraphDocument Document { get; }

        /// <summary>The node catalog.</summary>
        public NodeCatalog Catalog { get; }

        /// <summary>Edges ending at <paramref name="input"/> (more than one is itself a fault).</summary>
        public IReadOnlyList<GraphEdge> EdgesInto(SlotReference input) => into.TryGetValue(input, out var list) ? list : (IReadOnlyList<GraphEdge>)System.Array.Empty<GraphEdge>();

        /// <summary>Edges ending at any input of node <paramref name="nodeId"/>.</summary>
        public IReadOnlyList<GraphEdge> EdgesIntoNode(string nodeId) => intoNode.TryGetValue(nodeId, out var list) ? list : (IReadOnlyList<GraphEdge>)System.Array.Empty<GraphEdge>();

        /// <summary>
        /// <paramref name="start"/> and every slot upstream of it: for an input, the outputs feeding it;
        /// for an output, its node's inputs; and so on, each node's inputs once.
        /// </summary>
        public IEnumerable<GraphSlot> SlotsUpstreamOf(GraphSlot start) => SlotsUpstreamOf(new[] { start });

        /// <summary>The slots upstream of any of <paramref name="starts"/>, as <see cref="SlotsUpstreamOf(GraphSlot)"/> finds them, each once.</summary>
        public IEnumerable<GraphSlot> SlotsUpstreamOf(IEnumerable<GraphSlot> starts)
        {
            var seen = new HashSet<string>(System.StringComparer.Ordinal);
            var seenInputs = new HashSet<GraphSlot>();
            var pending = new Stack<GraphSlot>();
            foreach (var start in starts) pending.Push(start);
            while (pending.Count > 0)
            {
                var slot = pending.Pop();
                // An edge from an input slot (only in broken files) could lead back to an input already walked.
                if (slot.Direction == SlotDirection.Input && !seenInputs.Add(slot)) continue;
                yield return slot;
                if (slot.Direction == SlotDirection.Input)
                {
                    foreach (var edge in EdgesInto(slot.Reference))
                        if (Document.FindSlot(edge.Output) is GraphSlot from) pending.Push(from);
                }
                else if (seen.Add(slot.Node.Id))
                {
                    foreach (var input in slot.Node.Slots)
                        if (input.Direction == SlotDirection.Input) pending.Push(input);
                }
            }
        }

        private static void Add<TKey>(Dictionary<TKey, List<GraphEdge>> index, TKey key, GraphEdge edge) where TKey : notnull
        {
            if (!index.TryGetValue(key, out var list)) index[key] = list = new List<GraphEdge>();
            list.Add(edge);
        }
    }
}
