#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>A slot of a catalog node type, as a fresh node of that type has it.</summary>
    public sealed class SlotDefinition
    {
        internal SlotDefinition(string typeName, IReadOnlyList<string> alternativeTypeNames, int id, string name, string shaderName, SlotDirection direction, StageCapability stage, bool hidden, JsonObject fields)
        {
            AlternativeTypeNames = alternativeTypeNames;
            TypeName = typeName;
            Id = id;
            Name = name;
            ShaderName = shaderName;
            Direction = direction;
            Stage = stage;
            Hidden = hidden;
            Fields = fields;
        }

        /// <summary>The slot class's full name.</summary>
        public string TypeName { get; }

        /// <summary>
        /// Other classes the slot takes depending on a setting (Swizzle's output follows its mask
        /// length); empty for slots of one class.
        /// </summary>
        public IReadOnlyList<string> AlternativeTypeNames { get; }

        /// <summary>Whether <paramref name="typeName"/> is a class this slot can have.</summary>
        public bool Allows(string typeName)
        {
            if (typeName == TypeName) return true;
            foreach (var alternative in AlternativeTypeNames)
                if (alternative == typeName) return true;
            return false;
        }

        /// <summary>The slot id within the node.</summary>
        public int Id { get; }

        /// <summary>Display name (<c>m_DisplayName</c>).</summary>
        public string Name { get; }

        /// <summary>Name in generated code (<c>m_ShaderOutputName</c>).</summary>
        public string ShaderName { get; }

        /// <summary>Input or output.</summary>
        public SlotDirection Direction { get; }

        /// <summary>Stages the slot works in.</summary>
        public StageCapability Stage { get; }

        /// <summary>Whether the slot is hidden.</summary>
        public bool Hidden { get; }

        /// <summary>The slot class's own members after <c>m_StageCapability</c>, with a fresh node's values.</summary>
        public JsonObject Fields { get; }

        /// <summary>The value type the slot class declares.</summary>
        public SlotValueType ValueType => SlotTypes.ValueTypeOf(TypeName);

        /// <inheritdoc />
        public override string ToString() => $"{Name}({Id})";
    }
}
