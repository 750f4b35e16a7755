#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// Records every JSON edit made on this thread while it is open, so that they can be undone: each
    /// container (and string) edited keeps what it held before its first edit, and each node the edits
    /// marked changed is remembered. Undoing restores the trees exactly, text spans and changed flags
    /// included, so they write the same bytes as before. A mutation tried on a working graph is undone
    /// this way when its result does not validate, instead of trying it on a copy of the whole graph.
    /// </summary>
    internal sealed class JsonEditLog : IDisposable
    {
        [ThreadStatic] private static JsonEditLog? open;

        private readonly Dictionary<JsonNode, object?> before = new Dictionary<JsonNode, object?>();
        private readonly List<JsonNode> marked = new List<JsonNode>();
        private bool recording = true;

        private JsonEditLog() { }

        /// <summary>Starts recording on this thread; dispose (or <see cref="Undo"/>) to stop.</summary>
        /// <exception cref="InvalidOperationException">Another log is recording on this thread.</exception>
        public static JsonEditLog Start()
        {
            if (open != null) throw new InvalidOperationException("A JSON edit log is already recording on this thread.");
            return open = new JsonEditLog();
        }

        /// <summary>Called by a node about to change its content.</summary>
        internal static void Editing(JsonNode node)
        {
            var log = open;
            if (log != null && !log.before.ContainsKey(node)) log.before[node] = node.SaveContent();
        }

        /// <summary>Called by a node whose changed flag is being set.</summary>
        internal static void Marking(JsonNode node) => open?.marked.Add(node);

        /// <summary>Whether an edit was recorded.</summary>
        public bool Any => before.Count > 0 || marked.Count > 0;

        /// <summary>Stops recording (the edits stay).</summary>
        public void Dispose()
        {
            if (!recording) return;
            recording = false;
            if (ReferenceEquals(open, this)) open = null;
        }

        /// <summary>Stops recording and puts every node recorded back as it was when the log started.</summary>
        public void Undo()
        {
            Dispose();
            // Children are let go first, then taken back, since an edit may have moved one between containers.
            foreach (var node in before.Keys)
                foreach (var child in node.Children())
                    if (ReferenceEquals(child.Parent, node)) child.Detach();
            foreach (var entry in before)
            {
                entry.Key.RestoreContent(entry.Value);
                foreach (var child in entry.Key.Children()) child.Reattach(entry.Key);
            }
            foreach (var node in marked) node.ClearChanged();
            before.Clear();
            marked.Clear();
        }
    }
}
