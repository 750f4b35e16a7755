#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>What a new blackboard property looks like; the document gives it its ids and reference name.</summary>
    public sealed class PropertySpec
    {
        /// <summary>Describes a property of type <paramref name="typeName"/> shown as <paramref name="displayName"/>.</summary>
        public PropertySpec(string typeName, string displayName, JsonNode value)
        {
            TypeName = typeName;
            DisplayName = displayName;
            Value = value;
        }

        /// <summary>The property's C# type (e.g. <c>UnityEditor.ShaderGraph.Internal.Vector1ShaderProperty</c>).</summary>
        public string TypeName { get; }

        /// <summary>The blackboard name.</summary>
        public string DisplayName { get; }

        /// <summary>The default value (<c>m_Value</c>).</summary>
        public JsonNode Value { get; }

        /// <summary>Whether it shows in the material inspector.</summary>
        public bool Exposed { get; set; } = true;

        /// <summary><c>hlslDeclarationOverride</c>: 0 DoNotDeclare, 1 Global, 2 UnityPerMaterial, 3 HybridPerInstance (used when overridden).</summary>
        public int HlslDeclarationOverride { get; set; }

        /// <summary>The type's own members after <c>m_Value</c> (<c>m_FloatType</c>, <c>m_RangeValues</c>, ...), in declaration order.</summary>
        public List<KeyValuePair<string, JsonNode>> Fields { get; } = new List<KeyValuePair<string, JsonNode>>();
    }
}
