#nullable enable
namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>The literals true, false and null.</summary>
    public sealed class JsonLiteral : JsonNode
    {
        private readonly JsonKind kind;

        private JsonLiteral(JsonKind kind) => this.kind = kind;

        /// <summary>A new <c>true</c> or <c>false</c>.</summary>
        public static JsonLiteral FromBoolean(bool value) => new JsonLiteral(value ? JsonKind.True : JsonKind.False);

        /// <summary>A new <c>null</c>.</summary>
        public static JsonLiteral Null() => new JsonLiteral(JsonKind.Null);

        internal static JsonLiteral Parsed(JsonKind kind) => new JsonLiteral(kind);

        /// <inheritdoc />
        public override JsonKind Kind => kind;

        /// <summary>The literal's text.</summary>
        public string Text => kind == JsonKind.True ? "true" : kind == JsonKind.False ? "false" : "null";

        /// <inheritdoc />
        public override JsonNode Clone()
        {
            var clone = new JsonLiteral(kind);
            clone.CopySourceFrom(this);
            return clone;
        }
    }
}
