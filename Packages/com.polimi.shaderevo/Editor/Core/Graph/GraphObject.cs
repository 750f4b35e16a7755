#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// One object of a graph document (the graph itself, a node, a slot, a property, a target, ...)
    /// as a view over its JSON: reading a property reads the JSON, and edits write into it, so the
    /// document never holds two copies of the same fact. Objects of types ShaderEvo does not model
    /// are plain <see cref="GraphObject"/>s and are written back untouched.
    /// </summary>
    public class GraphObject
    {
        internal GraphObject(GraphDocument document, JsonObject json, string id, string typeName)
        {
            Document = document;
            Json = json;
            Id = id;
            TypeName = typeName;
        }

        /// <summary>The document this object belongs to.</summary>
        public GraphDocument Document { get; }

        /// <summary>
        /// The object's id: <c>m_ObjectId</c> in multi-JSON files; in legacy files the GUID the
        /// format identifies the object by (<c>m_GuidSerialized</c>), or for slots and other
        /// objects without one, <c>&lt;owner id&gt;/&lt;slot id&gt;</c>.
        /// </summary>
        public string Id { get; }

        /// <summary>The C# type's full name as written in the file (<c>m_Type</c> or <c>typeInfo.fullName</c>).</summary>
        public string TypeName { get; }

        /// <summary>The type name without its namespace.</summary>
        public string ShortTypeName => TypeName.Substring(TypeName.LastIndexOf('.') + 1);

        /// <summary>The object's JSON: the multi-JSON object, or in legacy files the parsed <c>JSONnodeData</c>.</summary>
        public JsonObject Json { get; }

        /// <summary>The serialization version <c>m_SGVersion</c> (multi-JSON; absent means 0 to Unity), or null.</summary>
        public int? SgVersion => Document.Format == DocumentFormat.MultiJson ? JsonRead.Int32(Json, "m_SGVersion", Id) ?? 0 : (int?)null;

        /// <summary>The legacy serialized element <c>{"typeInfo": ..., "JSONnodeData": "..."}</c> holding the object, or null.</summary>
        internal JsonObject? Element { get; set; }

        /// <inheritdoc />
        public override string ToString() => $"{ShortTypeName} {Id}";
    }
}
