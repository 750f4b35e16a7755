#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A titled group of nodes in the graph view.</summary>
    public sealed class GraphGroup : GraphObject
    {
        internal GraphGroup(GraphDocument document, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName) { }

        /// <summary>The group's title.</summary>
        public string Title => JsonRead.String(Json, "m_Title", Id) ?? "";
    }
}
