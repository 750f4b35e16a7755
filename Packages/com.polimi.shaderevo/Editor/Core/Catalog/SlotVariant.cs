#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>
    /// The slots a node has when a setting changes its layout (Sample Texture 2D in LOD or gradient
    /// mode gains mip inputs; Hue's offset slot follows its unit).
    /// </summary>
    public sealed class SlotVariant
    {
        internal SlotVariant(IReadOnlyList<KeyValuePair<string, JsonNode>> when, IReadOnlyList<SlotDefinition> slots)
        {
            When = when;
            Slots = slots;
        }

        /// <summary>The setting values (member or dotted path, and value) that select this layout.</summary>
        public IReadOnlyList<KeyValuePair<string, JsonNode>> When { get; }

        /// <summary>The slots of the layout, in the order Unity writes them.</summary>
        public IReadOnlyList<SlotDefinition> Slots { get; }

        /// <summary>Whether a node whose JSON is <paramref name="node"/> has every setting of <see cref="When"/>.</summary>
        public bool Matches(JsonObject node)
        {
            foreach (var condition in When)
            {
                var value = NodeDefinition.At(node, condition.Key);
                if (value == null || value.ToString() != condition.Value.ToString()) return false;
            }
            return true;
        }
    }
}
