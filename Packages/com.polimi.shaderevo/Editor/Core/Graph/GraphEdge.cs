#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>An edge from an output slot to an input slot.</summary>
    public sealed class GraphEdge
    {
        internal GraphEdge(SlotReference output, SlotReference input, JsonObject json, JsonObject? element)
        {
            Output = output;
            Input = input;
            Json = json;
            Element = element;
        }

        /// <summary>The output slot the edge starts at.</summary>
        public SlotReference Output { get; }

        /// <summary>The input slot the edge feeds.</summary>
        public SlotReference Input { get; }

        /// <summary>The edge's JSON (multi-JSON: the entry of <c>m_Edges</c>; legacy: the parsed <c>JSONnodeData</c>).</summary>
        public JsonObject Json { get; }

        /// <summary>The legacy serialized element holding the edge, or null.</summary>
        internal JsonObject? Element { get; }

        /// <inheritdoc />
        public override string ToString() => $"{Output} -> {Input}";
    }
}
