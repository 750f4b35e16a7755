using System.Collections.Generic;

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

        /// <summary>The document's text.</summary>
        public abstract string Write();

        /// <summary>Adds the JSON of a new edge and returns its model.</summary>
        public abstract GraphEdge AddEdge(SlotReference output, SlotReference input);

        /// <summary>Removes an edge's JSON.</summary>
        public abstract void RemoveEdge(GraphEdge edge);

        /// <summary>Removes a node's JSON (its slots and every reference to it; edges are already gone).</summary>
        public abstract void RemoveNode(GraphNode node);

        /// <summary>Puts the edges (JSON and model list) in the order Unity saves them in.</summary>
        public abstract void SortEdges(List<GraphEdge> edges);
    }
}
