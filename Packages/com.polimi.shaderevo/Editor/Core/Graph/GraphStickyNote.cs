#nullable enable
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A sticky note in the graph view.</summary>
    public sealed class GraphStickyNote : GraphObject
    {
        internal GraphStickyNote(GraphDocument document, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName) { }

        /// <summary>The note's title.</summary>
        public string Title => JsonRead.String(Json, "m_Title", Id) ?? "";

        /// <summary>The note's text.</summary>
        public string Content => JsonRead.String(Json, "m_Content", Id) ?? "";
    }
}
