#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A blackboard input: a property, a keyword or a dropdown.</summary>
    public sealed class ShaderInput : GraphObject
    {
        internal ShaderInput(GraphDocument document, JsonObject json, string id, string typeName, ShaderInputKind kind)
            : base(document, json, id, typeName)
        {
            Kind = kind;
        }

        /// <summary>Property, keyword or dropdown.</summary>
        public ShaderInputKind Kind { get; }

        /// <summary>The members every blackboard input has, in the order Shader Graph 14 writes them (before its kind's own).</summary>
        public static readonly System.Collections.Generic.IReadOnlyList<string> BaseMembers = new[]
        {
            "m_SGVersion", "m_Type", "m_ObjectId", "m_Guid", "m_Name", "m_DefaultRefNameVersion", "m_RefNameGeneratedByDisplayName",
            "m_DefaultReferenceName", "m_OverrideReferenceName", "m_GeneratePropertyBlock", "m_UseCustomSlotLabel", "m_CustomSlotLabel", "m_DismissedVersion",
        };

        /// <summary>The input's GUID (<c>m_Guid.m_GuidSerialized</c>, dashed form), or null.</summary>
        public string? Guid
        {
            get
            {
                var guid = JsonRead.Object(Json, "m_Guid", Id);
                return guid == null ? null : JsonRead.String(guid, "m_GuidSerialized", Id);
            }
        }

        /// <summary>The name shown on the blackboard (<c>m_Name</c>).</summary>
        public string DisplayName => JsonRead.String(Json, "m_Name", Id) ?? "";

        /// <summary>The name in shader code: the override when set, else the default reference name.</summary>
        public string ReferenceName
        {
            get
            {
                var overridden = JsonRead.String(Json, "m_OverrideReferenceName", Id);
                return string.IsNullOrEmpty(overridden) ? JsonRead.String(Json, "m_DefaultReferenceName", Id) ?? "" : overridden!;
            }
        }

        /// <summary>Whether the property shows in the material inspector (<c>m_GeneratePropertyBlock</c>).</summary>
        public bool Exposed => JsonRead.Boolean(Json, "m_GeneratePropertyBlock", Id) ?? true;

        /// <summary>The default value (<c>m_Value</c>), or null.</summary>
        public JsonNode? Value => Json["m_Value"];

        /// <summary>Replaces the default value; it should have the shape of the old one.</summary>
        public void SetValue(JsonNode value) => Json.Set("m_Value", value.Parent == null ? value : value.Clone());
    }
}
