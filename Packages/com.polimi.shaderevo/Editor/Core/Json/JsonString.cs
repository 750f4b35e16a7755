#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// A JSON string. Its value is decoded only when asked for. A string that holds JSON itself
    /// (legacy Shader Graph nodes and slots) can expose that JSON as a nested tree: editing the
    /// tree re-encodes the string, and an untouched tree leaves the original characters alone.
    /// </summary>
    public sealed class JsonString : JsonNode
    {
        private string? value;
        private JsonNode? nested;

        /// <summary>A string with the given value.</summary>
        public JsonString(string value) => this.value = value ?? throw new ArgumentNullException(nameof(value));

        internal JsonString() { }

        /// <inheritdoc />
        public override JsonKind Kind => JsonKind.String;

        /// <summary>The decoded value (for a string holding an edited nested tree, the tree printed as Unity would).</summary>
        public string Value
        {
            get
            {
                if (nested != null && nested.IsChanged) return JsonPrinter.Print(nested, 0, "\n");
                return value ??= JsonStringEscaper.Decode(Source!.Text, RawStart + 1, RawLength - 2);
            }
            set
            {
                if (value == null) throw new ArgumentNullException(nameof(value));
                JsonEditLog.Editing(this);
                if (nested != null) nested.Detach();
                nested = null;
                this.value = value;
                MarkChanged();
            }
        }

        /// <summary>The JSON nested in this string, if it was parsed with <see cref="JsonParser.ParseNested"/>.</summary>
        public JsonNode? Nested => nested;

        internal void SetNested(JsonNode tree)
        {
            tree.Attach(this);
            nested = tree;
        }

        internal override object? SaveContent() => (value, nested);

        internal override void RestoreContent(object? content) => (value, nested) = ((string?, JsonNode?))content!;

        internal override IEnumerable<JsonNode> Children() => nested == null ? Array.Empty<JsonNode>() : new[] { nested };

        /// <inheritdoc />
        public override JsonNode Clone()
        {
            var clone = new JsonString { value = value };
            clone.CopySourceFrom(this);
            if (nested != null) clone.SetNested(nested.Clone());
            return clone;
        }
    }
}
