#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Copies a set of nodes from one graph into another under fresh ids, with the edges among them,
    /// bringing what they read from the blackboard: property nodes their property (one of the same
    /// reference name and type already there is reused; a clashing name gets a fresh one) and keyword
    /// nodes their keyword (an identical one there is reused, else it is copied; see
    /// <see cref="CanCopy"/>). Dropdowns exist only in sub-graphs, which are never crossed.
    /// </summary>
    internal static class SubtreeCopier
    {
        /// <summary>Whether <paramref name="nodes"/> of <paramref name="donor"/> can be copied into <paramref name="child"/>: regular, sub-graph, property nodes, and keyword nodes whose keyword fits.</summary>
        public static bool CanCopy(IEnumerable<GraphNode> nodes, GraphDocument donor, GraphDocument child) =>
            nodes.All(n => n.Kind == NodeKind.Regular || n.Kind == NodeKind.SubGraph || n.Kind == NodeKind.Property
                || (n.Kind == NodeKind.Keyword && donor.FindInput(n.KeywordId ?? "") is ShaderInput keyword && KeywordFits(keyword, child)));

        /// <summary>
        /// Copies <paramref name="nodes"/> (sources first) of <paramref name="donor"/> into <paramref name="child"/>,
        /// each moved by (<paramref name="dx"/>, <paramref name="dy"/>), and connects them as they were; returns the copies by donor id.
        /// </summary>
        public static Dictionary<string, GraphNode> Copy(GraphDocument child, GraphDocument donor, IReadOnlyList<GraphNode> nodes, float dx, float dy)
        {
            var copies = new Dictionary<string, GraphNode>(StringComparer.Ordinal);
            foreach (var node in nodes)
            {
                var copy = NodeCopier.Copy(node, child, node.Position.X + dx, node.Position.Y + dy);
                if (node.Kind == NodeKind.Property && donor.FindInput(node.PropertyId ?? "") is ShaderInput property)
                    copy.SetSetting("m_Property", MultiJsonObjects.Reference(PropertyIn(child, property).Id));
                if (node.Kind == NodeKind.Keyword && donor.FindInput(node.KeywordId ?? "") is ShaderInput keyword)
                    copy.SetSetting("m_Keyword", MultiJsonObjects.Reference(KeywordIn(child, keyword).Id));
                copies[node.Id] = copy;
            }
            foreach (var edge in donor.Edges)
                if (copies.TryGetValue(edge.Output.NodeId, out var from) && copies.TryGetValue(edge.Input.NodeId, out var to))
                    child.Connect(from.FindSlot(edge.Output.SlotId)!, to.FindSlot(edge.Input.SlotId)!);
            return copies;
        }

        /// <summary>Whether <paramref name="child"/> has an identical keyword, or no input of that reference name.</summary>
        private static bool KeywordFits(ShaderInput keyword, GraphDocument child)
        {
            var named = child.FindInputByReferenceName(keyword.ReferenceName);
            return named == null || IsSameKeyword(named, keyword);
        }

        /// <summary>Same type and definition (entries, scope, default, ...): everything but the ids.</summary>
        private static bool IsSameKeyword(ShaderInput x, ShaderInput y)
        {
            if (x.Kind != ShaderInputKind.Keyword || x.TypeName != y.TypeName) return false;
            return Definition(x) == Definition(y);
        }

        private static string Definition(ShaderInput input)
        {
            var json = (JsonObject)input.Json.Clone();
            json.Remove("m_ObjectId");
            json.Remove("m_Guid");
            return JsonPrinter.Print(json, 0, "\n");
        }

        /// <summary>The child's keyword identical to <paramref name="keyword"/>, copied over when there is none (<see cref="KeywordFits"/> holds).</summary>
        private static ShaderInput KeywordIn(GraphDocument child, ShaderInput keyword) =>
            child.Keywords.FirstOrDefault(k => IsSameKeyword(k, keyword)) ?? child.CopyInput(keyword);

        /// <summary>
        /// The child's property matching <paramref name="property"/> (same reference name and type);
        /// else a copy of it, renamed from its display name when its reference name is taken.
        /// </summary>
        private static ShaderInput PropertyIn(GraphDocument child, ShaderInput property)
        {
            var named = child.FindInputByReferenceName(property.ReferenceName);
            if (named != null && named.Kind == ShaderInputKind.Property && named.TypeName == property.TypeName) return named;
            if (named == null) return child.CopyInput(property);
            var spec = new PropertySpec(property.TypeName, property.DisplayName, property.Value?.Clone() ?? new JsonString("")) { Exposed = property.Exposed };
            bool own = false;
            foreach (var member in property.Json.Members)
            {
                if (own) spec.Fields.Add(new KeyValuePair<string, JsonNode>(member.Key, member.Value.Clone()));
                own |= member.Key == "m_Value";
            }
            return child.AddProperty(spec);
        }
    }
}
