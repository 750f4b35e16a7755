#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The JSON every multi-JSON object starts with, and the reference form objects point at each other with.</summary>
    internal static class MultiJsonObjects
    {
        /// <summary><c>m_SGVersion</c>, <c>m_Type</c>, <c>m_ObjectId</c>: the header of every object.</summary>
        public static JsonObject Header(string type, string id, int version) => new JsonObject()
            .Set("m_SGVersion", JsonNumber.FromInteger(version))
            .Set("m_Type", new JsonString(type))
            .Set("m_ObjectId", new JsonString(id));

        /// <summary>A reference <c>{"m_Id": id}</c>; <c>""</c> is the null reference.</summary>
        public static JsonObject Reference(string id) => new JsonObject().Set("m_Id", new JsonString(id));
    }
}
