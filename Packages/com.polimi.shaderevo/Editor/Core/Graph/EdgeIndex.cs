#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// A document's edges by the input they end at and by the node they leave, built on first use and
    /// kept up to date edge by edge, so that finding what feeds an input, or what is downstream of a
    /// node, costs what it finds rather than a scan of every edge.
    /// </summary>
    internal sealed class EdgeIndex
    {
        private readonly List<GraphEdge> edges;
        private Dictionary<SlotReference, GraphEdge>? into;
        private bool inputFedTwice;
        private Dictionary<string, List<GraphEdge>>? leaving;

        /// <summary>An index over <paramref name="edges"/>, the document's own list, which it reads and never changes.</summary>
        public EdgeIndex(List<GraphEdge> edges) => this.edges = edges;

        /// <summary>The edge into <paramref name="input"/>: the first in the list when a broken file feeds an input twice.</summary>
        public GraphEdge? Into(SlotReference input)
        {
            if (into == null && !inputFedTwice)
            {
                var index = new Dictionary<SlotReference, GraphEdge>(edges.Count);
                foreach (var edge in edges)
                    if (!index.ContainsKey(edge.Input)) index[edge.Input] = edge;
                    else inputFedTwice = true;
                into = inputFedTwice ? null : index;
            }
            if (into == null) return edges.Find(e => e.Input.Equals(input));
            return into.TryGetValue(input, out var found) ? found : null;
        }

        /// <summary>The edges leaving node <paramref name="nodeId"/> (none: an empty list).</summary>
        public IReadOnlyList<GraphEdge> Leaving(string nodeId)
        {
            if (leaving == null)
            {
                leaving = new Dictionary<string, List<GraphEdge>>(StringComparer.Ordinal);
                foreach (var edge in edges) ListOf(leaving, edge.Output.NodeId).Add(edge);
            }
            return leaving.TryGetValue(nodeId, out var list) ? list : (IReadOnlyList<GraphEdge>)Array.Empty<GraphEdge>();
        }

        /// <summary>Called after <paramref name="edge"/> joined the list (its input had no edge).</summary>
        public void Added(GraphEdge edge)
        {
            if (into != null) into[edge.Input] = edge;
            if (leaving != null) ListOf(leaving, edge.Output.NodeId).Add(edge);
        }

        /// <summary>Called after <paramref name="edge"/> left the list.</summary>
        public void Removed(GraphEdge edge)
        {
            if (into != null && into.TryGetValue(edge.Input, out var indexed) && ReferenceEquals(indexed, edge)) into.Remove(edge.Input);
            if (leaving != null && leaving.TryGetValue(edge.Output.NodeId, out var list)) list.Remove(edge);
        }

        /// <summary>Forgets everything (edges read from a file are added without telling): rebuilt on next use.</summary>
        public void Reset()
        {
            into = null;
            inputFedTwice = false;
            leaving = null;
        }

        private static List<GraphEdge> ListOf(Dictionary<string, List<GraphEdge>> index, string nodeId)
        {
            if (!index.TryGetValue(nodeId, out var list)) index[nodeId] = list = new List<GraphEdge>();
            return list;
        }
    }
}
