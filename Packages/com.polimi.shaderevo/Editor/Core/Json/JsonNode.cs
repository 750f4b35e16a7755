#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// A node of a lossless JSON tree. A node parsed from text remembers the exact characters it
    /// came from and writes them back unchanged until it (or something inside it) is edited, so an
    /// untouched file re-serializes byte for byte and an edit only reformats what it touched.
    /// </summary>
    public abstract class JsonNode
    {
        private JsonNode? parent;
        private JsonSource? source;
        private int start;
        private int length;
        private int depth;
        private bool changed = true;

        /// <summary>The container holding this node, or the string whose nested JSON this is.</summary>
        public JsonNode? Parent => parent;

        /// <summary>The text this node was parsed from; null for nodes built in code.</summary>
        public JsonSource? Source => source;

        /// <summary>Offset of the node's first character in <see cref="Source"/>.</summary>
        public int SourceOffset => start;

        /// <summary>True when the node no longer matches the text it was parsed from (always true for built nodes).</summary>
        public bool IsChanged => changed;

        /// <summary>What kind of JSON value this is.</summary>
        public abstract JsonKind Kind { get; }

        /// <summary>A deep copy that keeps the original text of unchanged parts, detached from any parent.</summary>
        public abstract JsonNode Clone();

        /// <summary>Indentation depth the node had where it was parsed.</summary>
        internal int SourceDepth => depth;

        internal int RawStart => start;

        internal int RawLength => length;

        internal void SetSource(JsonSource text, int offset, int count, int nesting)
        {
            source = text;
            start = offset;
            length = count;
            depth = nesting;
            changed = false;
        }

        /// <summary>Copies the source span of <paramref name="original"/> onto this clone.</summary>
        internal void CopySourceFrom(JsonNode original)
        {
            source = original.source;
            start = original.start;
            length = original.length;
            depth = original.depth;
            changed = original.changed;
        }

        internal void Attach(JsonNode owner)
        {
            if (parent != null && !ReferenceEquals(parent, owner))
                throw new InvalidOperationException("This JSON node already belongs to another container; clone it first.");
            parent = owner;
        }

        internal void Detach() => parent = null;

        /// <summary>Makes <paramref name="owner"/> the parent again, as an undone edit had it (see <see cref="JsonEditLog"/>).</summary>
        internal void Reattach(JsonNode owner) => parent = owner;

        /// <summary>Marks this node and everything that contains it as needing to be re-serialized.</summary>
        internal void MarkChanged()
        {
            for (JsonNode? node = this; node != null && !node.changed; node = node.parent)
            {
                JsonEditLog.Marking(node);
                node.changed = true;
            }
        }

        /// <summary>Clears the changed flag an undone edit set (see <see cref="JsonEditLog"/>).</summary>
        internal void ClearChanged() => changed = false;

        /// <summary>What the node holds (members, items, a string's value), for <see cref="JsonEditLog"/> to put back; null for values that cannot change.</summary>
        internal virtual object? SaveContent() => null;

        /// <summary>Puts back what <see cref="SaveContent"/> returned.</summary>
        internal virtual void RestoreContent(object? content) { }

        /// <summary>The nodes this one holds directly.</summary>
        internal virtual IEnumerable<JsonNode> Children() => Array.Empty<JsonNode>();

        /// <summary>An error located at this node, naming the file, line and column.</summary>
        public ShaderGraphFormatException Error(string problem, string? objectId = null)
        {
            if (source == null) return new ShaderGraphFormatException("(in memory)", problem, 0, 0, objectId);
            var (line, column) = source.FileLineColumn(start);
            return new ShaderGraphFormatException(source.Origin, problem + source.Describe(start), line, column, objectId);
        }

        /// <summary>Compact description of the kind, for error messages ("a number", "an array").</summary>
        public string KindName => Kind switch
        {
            JsonKind.Object => "an object",
            JsonKind.Array => "an array",
            JsonKind.String => "a string",
            JsonKind.Number => "a number",
            JsonKind.True => "true",
            JsonKind.False => "false",
            _ => "null",
        };

        /// <summary>The node as Unity would print it at the top level, with LF line endings.</summary>
        public override string ToString() => JsonPrinter.Print(this, 0, "\n");
    }
}
