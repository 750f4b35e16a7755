#nullable enable
using System;
using System.Collections.Generic;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// How one on-disk format stores the graph: it builds the document's model from the JSON, turns
    /// edits into JSON changes, and writes the text back.
    /// </summary>
    internal abstract class DocumentLayout
    {
        protected DocumentLayout(GraphDocument document) => Document = document;

        protected GraphDocument Document { get; }

        /// <summary>Fills the document's model from the parsed JSON.</summary>
        public abstract void Build();

        /// <summary>Appends the document's text to <paramref name="builder"/>.</summary>
        public abstract void Write(StringBuilder builder);

        /// <summary>A way back to this layout's present state for a new document, or null when the format has none (see <see cref="GraphDocument.Checkpoint"/>).</summary>
        public virtual Func<GraphDocument, DocumentLayout>? Snapshot() => null;

        /// <summary>Adds the JSON of a new edge and returns its model.</summary>
        public abstract GraphEdge AddEdge(SlotReference output, SlotReference input);

        /// <summary>Removes an edge's JSON.</summary>
        public abstract void RemoveEdge(GraphEdge edge);

        /// <summary>Removes the nodes' JSON (their slots and every reference to them; edges are already gone).</summary>
        public abstract void RemoveNodes(IReadOnlyCollection<GraphNode> nodes);

        /// <summary>Puts the edges (JSON and model list) in the order Unity saves them in.</summary>
        public abstract void SortEdges(List<GraphEdge> edges);

        /// <summary>Warns about edges whose node or slot is missing (Unity drops them on load).</summary>
        protected void CheckEdges()
        {
            var document = Document;
            foreach (var edge in document.edges)
            {
                foreach (var end in new[] { edge.Output, edge.Input })
                {
                    var node = document.FindNode(end.NodeId);
                    if (node == null) document.Fail(end.NodeId, $"the edge {edge} refers to node {end.NodeId}, which is not in the graph; Unity drops the edge on load");
                    else if (node.FindSlot(end.SlotId) == null) document.Fail(end.NodeId, $"the edge {edge} refers to slot {end.SlotId}, which node {node.ShortTypeName} {node.Id} does not have; Unity drops the edge on load");
                }
            }
        }

        /// <summary>The file's line ending, as its first line has it.</summary>
        protected static string NewlineOf(string text)
        {
            int lineEnd = text.IndexOf('\n');
            return lineEnd > 0 && text[lineEnd - 1] == '\r' ? "\r\n" : "\n";
        }

        /// <summary>Removes <paramref name="item"/> (by reference) from <paramref name="list"/>.</summary>
        protected static void RemoveItem(JsonArray list, JsonNode item)
        {
            for (int i = 0; i < list.Count; i++)
            {
                if (!ReferenceEquals(list[i], item)) continue;
                list.RemoveAt(i);
                return;
            }
        }
    }
}
