#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A slot of a node: an input or output port with a type, a stage capability and a value.</summary>
    public sealed class GraphSlot : GraphObject
    {
        internal GraphSlot(GraphDocument document, GraphNode node, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName)
        {
            Node = node;
            SlotId = JsonRead.Int32(json, "m_Id", node.Id) ?? throw json.Error($"expected the slot of a {node.ShortTypeName} node to have an integer \"m_Id\"", node.Id);
        }

        /// <summary>The members every slot has, in the order Shader Graph 14 writes them (before the class's own).</summary>
        public static readonly System.Collections.Generic.IReadOnlyList<string> BaseMembers = new[]
        {
            "m_SGVersion", "m_Type", "m_ObjectId", "m_Id", "m_DisplayName", "m_SlotType", "m_Hidden", "m_ShaderOutputName", "m_StageCapability",
        };

        /// <summary>The node the slot belongs to.</summary>
        public GraphNode Node { get; }

        /// <summary>The slot id (<c>m_Id</c>), unique within its node; edges address slots by (node, slot id).</summary>
        public int SlotId { get; }

        /// <summary>The name shown on the node.</summary>
        public string DisplayName => JsonRead.String(Json, "m_DisplayName", Node.Id) ?? "";

        /// <summary>The name used in generated shader code.</summary>
        public string ShaderOutputName => JsonRead.String(Json, "m_ShaderOutputName", Node.Id) ?? "";

        /// <summary>Input or output.</summary>
        public SlotDirection Direction
        {
            get
            {
                int type = JsonRead.Int32(Json, "m_SlotType", Node.Id) ?? 0;
                if (type != 0 && type != 1)
                    throw Json["m_SlotType"]!.Error($"expected \"m_SlotType\" of slot {SlotId} to be 0 (input) or 1 (output), found {type}", Node.Id);
                return (SlotDirection)type;
            }
        }

        /// <summary>The stages the slot works in (<c>m_StageCapability</c>; <c>m_ShaderStage</c> in 2018 files).</summary>
        public StageCapability Stage =>
            (StageCapability)(JsonRead.Int32(Json, "m_StageCapability", Node.Id) ?? JsonRead.Int32(Json, "m_ShaderStage", Node.Id) ?? 0);

        /// <summary>Whether the slot is hidden on the node.</summary>
        public bool Hidden => JsonRead.Boolean(Json, "m_Hidden", Node.Id) ?? false;

        /// <summary>The slot's own value (<c>m_Value</c>: a number, a vector object, a bool, a matrix, ...), or null.</summary>
        public JsonNode? Value => Json["m_Value"];

        /// <summary>The code default (<c>m_DefaultValue</c>), or null.</summary>
        public JsonNode? DefaultValue => Json["m_DefaultValue"];

        /// <summary>
        /// Replaces the slot's value. The new value should have the shape of the old one (a number for
        /// Vector1 slots, an object with x, y, z, w for vectors, ...).
        /// </summary>
        public void SetValue(JsonNode value) => Json.Set("m_Value", value.Parent == null ? value : value.Clone());

        /// <summary>The slot as (node id, slot id), the form edges use.</summary>
        public SlotReference Reference => new SlotReference(Node.Id, SlotId);

        /// <inheritdoc />
        public override string ToString() => $"{Node.ShortTypeName}.{DisplayName}({SlotId})";
    }
}
