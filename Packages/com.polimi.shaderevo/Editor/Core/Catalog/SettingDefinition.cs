#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>A node setting a user can change (blend mode, hash type, unit, ...), with its allowed values.</summary>
    public sealed class SettingDefinition
    {
        internal SettingDefinition(string name, JsonNode defaultValue, IReadOnlyList<JsonNode> values, IReadOnlyList<string> labels)
        {
            Name = name;
            Default = defaultValue;
            Values = values;
            Labels = labels;
        }

        /// <summary>The JSON member (e.g. <c>m_BlendMode</c>), or a dotted path into a nested one (<c>m_Conversion.from</c>).</summary>
        public string Name { get; }

        /// <summary>A fresh node's value.</summary>
        public JsonNode Default { get; }

        /// <summary>Every allowed value.</summary>
        public IReadOnlyList<JsonNode> Values { get; }

        /// <summary>Names for the values, parallel to <see cref="Values"/> (may be empty).</summary>
        public IReadOnlyList<string> Labels { get; }
    }
}
