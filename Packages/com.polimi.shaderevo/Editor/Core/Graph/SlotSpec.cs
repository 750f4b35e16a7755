#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>What a new slot looks like; the document gives it its object id.</summary>
    public sealed class SlotSpec
    {
        /// <summary>Describes a slot.</summary>
        public SlotSpec(string typeName, int slotId, string displayName, SlotDirection direction, string shaderOutputName, StageCapability stage)
        {
            TypeName = typeName;
            SlotId = slotId;
            DisplayName = displayName;
            Direction = direction;
            ShaderOutputName = shaderOutputName;
            Stage = stage;
        }

        /// <summary>The slot's C# type (e.g. <c>UnityEditor.ShaderGraph.DynamicVectorMaterialSlot</c>).</summary>
        public string TypeName { get; }

        /// <summary>The slot id within its node.</summary>
        public int SlotId { get; }

        /// <summary>The name shown on the node.</summary>
        public string DisplayName { get; }

        /// <summary>Input or output.</summary>
        public SlotDirection Direction { get; }

        /// <summary>The name in generated code.</summary>
        public string ShaderOutputName { get; }

        /// <summary>The stages the slot works in.</summary>
        public StageCapability Stage { get; }

        /// <summary>Whether the slot is hidden.</summary>
        public bool Hidden { get; set; }

        /// <summary>The slot type's own members after the common ones (<c>m_Value</c>, <c>m_DefaultValue</c>, <c>m_Labels</c>, ...), in declaration order.</summary>
        public List<KeyValuePair<string, JsonNode>> Fields { get; } = new List<KeyValuePair<string, JsonNode>>();
    }
}
