#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A blackboard category (Shader Graph 12+): a named list of inputs. The default category has an empty name.</summary>
    public sealed class GraphCategory : GraphObject
    {
        internal GraphCategory(GraphDocument document, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName) { }

        /// <summary>The category's name; empty for the default category.</summary>
        public string Name => JsonRead.String(Json, "m_Name", Id) ?? "";

        /// <summary>Ids of the inputs listed in the category.</summary>
        public IReadOnlyList<string> ChildIds
        {
            get
            {
                var result = new List<string>();
                var list = JsonRead.Array(Json, "m_ChildObjectList", Id);
                if (list == null) return result;
                foreach (var item in list.Items)
                {
                    var id = JsonRead.ReferenceId(item, "m_ChildObjectList", Id);
                    if (id != null) result.Add(id);
                }
                return result;
            }
        }
    }
}
