#nullable enable
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Genome
{
    /// <summary>
    /// A constant of the genome: an unconnected input's value, a block's own value, a Color node's color
    /// or a property's default, with the range it may move in.
    /// </summary>
    public sealed class Leaf
    {
        internal Leaf(GraphNode node, JsonObject owner, string key, string description, double low, double high, bool relative)
        {
            Node = node;
            Owner = owner;
            Key = key;
            Description = description;
            Low = low;
            High = high;
            Relative = relative;
        }

        /// <summary>The node the constant belongs to (for a property default, the property node reading it).</summary>
        public GraphNode Node { get; }

        /// <summary>The JSON object holding the value.</summary>
        public JsonObject Owner { get; }

        /// <summary>The member of <see cref="Owner"/> that is the value (<c>m_Value</c>, <c>color</c>).</summary>
        public string Key { get; }

        /// <summary>What the constant is, for a person.</summary>
        public string Description { get; }

        /// <summary>Lowest value of the range (ignored when <see cref="Relative"/>).</summary>
        public double Low { get; }

        /// <summary>Highest value of the range (ignored when <see cref="Relative"/>).</summary>
        public double High { get; }

        /// <summary>True when the range is ±max(1, 2|v|) around the current value v (values with no natural bounds).</summary>
        public bool Relative { get; }

        /// <summary>The current value: a number, or an object of numbers (vector or color).</summary>
        public JsonNode Value => Owner[Key]!;
    }
}
