using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>A slot of a catalog node type, as a fresh node of that type has it.</summary>
    public sealed class SlotDefinition
    {
        internal SlotDefinition(string typeName, int id, string name, string shaderName, SlotDirection direction, StageCapability stage, bool hidden, JsonObject fields)
        {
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
