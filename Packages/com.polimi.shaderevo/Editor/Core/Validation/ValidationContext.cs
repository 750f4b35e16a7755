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

        private static void Add<TKey>(Dictionary<TKey, List<GraphEdge>> index, TKey key, GraphEdge edge) where TKey : notnull
        {
            if (!index.TryGetValue(key, out var list)) index[key] = list = new List<GraphEdge>();
            list.Add(edge);
        }
    }
}
