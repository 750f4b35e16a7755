#nullable enable
using System;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// A multi-JSON document as it was at <see cref="GraphDocument.Checkpoint"/>, to go back to: the
    /// JSON edits made on this thread since are recorded, and <see cref="Undo"/> reverts them and
    /// builds a document over the same objects, what <see cref="GraphDocument.Copy"/> would have given
    /// at the checkpoint. Trying an edit this way costs what the edit touches, not a copy of the graph.
    /// </summary>
    internal sealed class DocumentCheckpoint : IDisposable
    {
        private readonly GraphDocument document;
        private readonly Func<GraphDocument, DocumentLayout> layout;
        private readonly JsonEditLog log;

        public DocumentCheckpoint(GraphDocument document, Func<GraphDocument, DocumentLayout> layout)
        {
            this.document = document;
            this.layout = layout;
            log = JsonEditLog.Start();
        }

        /// <summary>Whether the JSON was edited since the checkpoint.</summary>
        public bool Edited => log.Any;

        /// <summary>Keeps the edits and stops recording.</summary>
        public void Dispose() => log.Dispose();

        /// <summary>
        /// Reverts the edits and returns the document as it was, a new object with its own id source
        /// (the edited one, whose model no longer matches its JSON, must not be used again).
        /// </summary>
        public GraphDocument Undo()
        {
            log.Undo();
            return document.Rebuilt(layout);
        }
    }
}
