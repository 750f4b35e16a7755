#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A node of the graph with its slots and node-specific settings.</summary>
    public sealed class GraphNode : GraphObject
    {
        private readonly List<GraphSlot> slots = new List<GraphSlot>();

        internal GraphNode(GraphDocument document, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName)
        {
            Kind = KindOf(typeName);
        }

        /// <summary>The node's role.</summary>
        public NodeKind Kind { get; }

        /// <summary>The node's title (<c>m_Name</c>); for blocks the descriptor such as <c>SurfaceDescription.BaseColor</c>.</summary>
        public string Name => JsonRead.String(Json, "m_Name", Id) ?? "";

        /// <summary>The slots in the order the file lists them (Unity's code order).</summary>
        public IReadOnlyList<GraphSlot> Slots => slots;

        /// <summary>The slot with id <paramref name="slotId"/>, or null.</summary>
        public GraphSlot? FindSlot(int slotId)
        {
            foreach (var slot in slots)
                if (slot.SlotId == slotId) return slot;
            return null;
        }

        /// <summary>The id of the group the node is in, or null.</summary>
        public string? GroupId
        {
            get
            {
                if (Document.Format == DocumentFormat.MultiJson) return JsonRead.MemberReferenceId(Json, "m_Group", Id);
                var guid = JsonRead.String(Json, "m_GroupGuidSerialized", Id);
                return string.IsNullOrEmpty(guid) || guid == GraphDocument.EmptyGuid ? null : guid;
            }
        }

        /// <summary>The node's position in the graph view (top-left corner).</summary>
        public (float X, float Y) Position
        {
            get
            {
                var rect = PositionObject();
                if (rect == null) return (0, 0);
                return (JsonRead.Float(rect, "x", Id) ?? 0, JsonRead.Float(rect, "y", Id) ?? 0);
            }
        }

        /// <summary>The node's drawn size (often 0 in files: Unity lays the node out itself).</summary>
        public (float Width, float Height) Size
        {
            get
            {
                var rect = PositionObject();
                if (rect == null) return (0, 0);
                return (JsonRead.Float(rect, "width", Id) ?? 0, JsonRead.Float(rect, "height", Id) ?? 0);
            }
        }

        /// <summary>Moves the node; only the position numbers change.</summary>
        public void MoveTo(float x, float y)
        {
            var rect = PositionObject() ?? throw Json.Error("expected the node to have \"m_DrawState\": {\"m_Position\": {...}}", Id);
            SetNumber(rect, "x", x);
            SetNumber(rect, "y", y);
        }

        /// <summary>
        /// Members of the node's JSON that belong to its type rather than to every node (for example
        /// <c>m_BlendMode</c>, <c>m_HashType</c>, <c>m_Value</c>), in file order.
        /// </summary>
        public IReadOnlyList<KeyValuePair<string, JsonNode>> Settings
        {
            get
            {
                var common = Document.Format == DocumentFormat.MultiJson ? CommonMultiJsonFields : CommonLegacyFields;
                var result = new List<KeyValuePair<string, JsonNode>>();
                foreach (var member in Json.Members)
                    if (!common.Contains(member.Key)) result.Add(member);
                return result;
            }
        }

        /// <summary>The value of setting <paramref name="name"/> (a member, or a dotted path such as <c>m_Conversion.from</c>), or null.</summary>
        public JsonNode? GetSetting(string name)
        {
            JsonNode? node = Json;
            foreach (var part in name.Split('.')) node = (node as JsonObject)?[part];
            return node;
        }

        /// <summary>
        /// Changes setting <paramref name="name"/> (a member, or a dotted path into one), keeping its place
        /// among the members (appended when new). The value is copied if it already sits in a tree.
        /// </summary>
        public void SetSetting(string name, JsonNode value)
        {
            var common = Document.Format == DocumentFormat.MultiJson ? CommonMultiJsonFields : CommonLegacyFields;
            var path = name.Split('.');
            if (common.Contains(path[0])) throw new ArgumentException($"\"{name}\" is common to every node, not a setting; use the dedicated API.", nameof(name));
            var owner = Json;
            for (int i = 0; i < path.Length - 1; i++)
                owner = owner[path[i]] as JsonObject ?? throw new ArgumentException($"the node has no object member \"{path[i]}\" for setting \"{name}\"", nameof(name));
            owner.Set(path[path.Length - 1], value.Parent == null ? value : value.Clone());
        }

        /// <summary>For a block node, its descriptor (<c>m_SerializedDescriptor</c>, e.g. <c>SurfaceDescription.BaseColor</c>).</summary>
        public string? BlockDescriptor => Kind == NodeKind.Block ? JsonRead.String(Json, "m_SerializedDescriptor", Id) : null;

        /// <summary>For a property node, the id of the property it reads (legacy: the property GUID).</summary>
        public string? PropertyId => Kind != NodeKind.Property ? null
            : Document.Format == DocumentFormat.MultiJson ? JsonRead.MemberReferenceId(Json, "m_Property", Id)
            : NonEmpty(JsonRead.String(Json, "m_PropertyGuidSerialized", Id));

        /// <summary>For a keyword node, the id of its keyword (legacy: the keyword GUID).</summary>
        public string? KeywordId => Kind != NodeKind.Keyword ? null
            : Document.Format == DocumentFormat.MultiJson ? JsonRead.MemberReferenceId(Json, "m_Keyword", Id)
            : NonEmpty(JsonRead.String(Json, "m_KeywordGuidSerialized", Id));

        /// <summary>For a sub-graph node, the asset GUID of the sub-graph it uses, or null.</summary>
        public string? SubGraphAssetGuid
        {
            get
            {
                if (Kind != NodeKind.SubGraph) return null;
                var holder = Json["m_SerializedSubGraph"] as JsonString;
                if (holder == null || holder.Value.Length == 0) return null;
                var tree = JsonParser.ParseNested(holder, "the serialized sub-graph reference") as JsonObject;
                var reference = tree == null ? null : JsonRead.Object(tree, "subGraph", Id);
                return reference == null ? null : NonEmpty(JsonRead.String(reference, "guid", Id));
            }
        }

        internal void AddSlot(GraphSlot slot) => slots.Add(slot);

        internal void ReplaceSlotViews(List<GraphSlot> replacement)
        {
            slots.Clear();
            slots.AddRange(replacement);
        }

        private JsonObject? PositionObject()
        {
            var drawState = JsonRead.Object(Json, "m_DrawState", Id);
            return drawState == null ? null : JsonRead.Object(drawState, "m_Position", Id);
        }

        private static void SetNumber(JsonObject owner, string key, float value)
        {
            var current = owner[key] as JsonNumber;
            if (current != null && current.ToSingle().Equals(value)) return;
            owner.Set(key, JsonNumber.FromFloat(value));
        }

        private static string? NonEmpty(string? value) => string.IsNullOrEmpty(value) || value == GraphDocument.EmptyGuid ? null : value;

        private static NodeKind KindOf(string typeName)
        {
            string name = typeName.Substring(typeName.LastIndexOf('.') + 1);
            switch (name)
            {
                case "BlockNode": return NodeKind.Block;
                case "PropertyNode": return NodeKind.Property;
                case "KeywordNode": return NodeKind.Keyword;
                case "SubGraphNode": return NodeKind.SubGraph;
                case "SubGraphOutputNode": return NodeKind.SubGraphOutput;
            }
            return name.EndsWith("MasterNode", StringComparison.Ordinal) ? NodeKind.Master : NodeKind.Regular;
        }

        /// <summary>The members every node has, in the order Shader Graph 14 writes them (before the type's own).</summary>
        public static readonly IReadOnlyList<string> BaseMembers = new[]
        {
            "m_SGVersion", "m_Type", "m_ObjectId", "m_Group", "m_Name", "m_DrawState", "m_Slots", "synonyms",
            "m_Precision", "m_PreviewExpanded", "m_DismissedVersion", "m_PreviewMode", "m_CustomColors",
        };

        internal static readonly HashSet<string> CommonMultiJsonFields = new HashSet<string>(BaseMembers, StringComparer.Ordinal);

        internal static readonly HashSet<string> CommonLegacyFields = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_GuidSerialized", "m_GroupGuidSerialized", "m_Name", "m_NodeVersion", "m_DrawState", "m_SerializableSlots",
            "m_Precision", "m_PreviewExpanded", "m_CustomColors",
        };
    }
}
