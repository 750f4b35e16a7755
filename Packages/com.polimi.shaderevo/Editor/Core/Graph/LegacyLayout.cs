#nullable enable
using System;
using System.Collections.Generic;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// The legacy format (Shader Graph 8 and older): one JSON object whose nodes, slots, edges and
    /// properties are "serialized elements", <c>{"typeInfo": {"fullName": ...}, "JSONnodeData": "..."}</c>,
    /// with the element's own JSON escaped into the string. Those strings are parsed as nested trees,
    /// so an edit re-encodes only the strings it touched.
    /// </summary>
    internal sealed class LegacyLayout : DocumentLayout
    {
        private const string EdgeType = "UnityEditor.Graphing.Edge";
        private readonly JsonObject root;
        private readonly string prefix;
        private readonly string suffix;
        private readonly string newline;
        private readonly NameTable names = new NameTable();

        public LegacyLayout(GraphDocument document, List<JsonSource> pieces, string prefix, JsonObject root, int afterRoot)
            : base(document)
        {
            this.root = root;
            this.prefix = prefix;
            var rest = new StringBuilder();
            for (int p = 0; p < pieces.Count; p++)
            {
                var source = pieces[p];
                string text = source.Text;
                int from = p == 0 ? afterRoot : 0;
                for (int i = from; i < text.Length; i++)
                {
                    char c = text[i];
                    if (JsonParser.IsWhitespace(c)) continue;
                    var (line, column) = source.LineColumn(i);
                    throw new ShaderGraphFormatException(source.Origin, $"expected the end of the file after the legacy graph object, found '{c}'", line, column);
                }
                rest.Append(text, from, text.Length - from);
            }
            suffix = rest.ToString();
            newline = NewlineOf(pieces[0].Text);
        }

        public override void Build()
        {
            var document = Document;
            var guid = JsonRead.Object(root, "m_GUID", null);
            document.Root = new GraphObject(document, root, guid == null ? "" : JsonRead.String(guid, "m_GuidSerialized", null) ?? "", "UnityEditor.ShaderGraph.GraphData");

            ReadInputs("m_SerializedProperties", ShaderInputKind.Property, document.properties);
            ReadInputs("m_SerializedKeywords", ShaderInputKind.Keyword, document.keywords);
            int index = 0;
            foreach (var element in Elements("m_SerializableNodes"))
            {
                var (type, json) = Unpack(element, "node", index++, null);
                var id = JsonRead.String(json, "m_GuidSerialized", null);
                if (string.IsNullOrEmpty(id)) throw json.Error($"expected the {type} node to have \"m_GuidSerialized\"");
                var node = new GraphNode(document, json, id!, type) { Element = element };
                int slotIndex = 0;
                foreach (var slotElement in Elements(json, "m_SerializableSlots", id))
                {
                    var (slotType, slotJson) = Unpack(slotElement, "slot", slotIndex++, id);
                    var slotId = JsonRead.Int32(slotJson, "m_Id", id) ?? throw slotJson.Error("expected the slot to have an integer \"m_Id\"", id);
                    node.AddSlot(new GraphSlot(document, node, slotJson, id + "/" + slotId, slotType) { Element = slotElement });
                }
                document.Register(node);
                foreach (var slot in node.Slots) document.Register(slot);
                document.nodes.Add(node);
            }
            foreach (var item in JsonRead.Array(root, "m_Groups", null)?.Items ?? Array.Empty<JsonNode>())
            {
                var json = item as JsonObject ?? throw item.Error("expected an entry of \"m_Groups\" to be an object");
                var group = new GraphGroup(document, json, JsonRead.String(json, "m_GuidSerialized", null) ?? "", "UnityEditor.ShaderGraph.GroupData");
                document.Register(group);
                document.groups.Add(group);
            }
            foreach (var item in JsonRead.Array(root, "m_StickyNotes", null)?.Items ?? Array.Empty<JsonNode>())
            {
                var json = item as JsonObject ?? throw item.Error("expected an entry of \"m_StickyNotes\" to be an object");
                var note = new GraphStickyNote(document, json, JsonRead.String(json, "m_GuidSerialized", null) ?? "", "UnityEditor.ShaderGraph.StickyNoteData");
                document.Register(note);
                document.stickyNotes.Add(note);
            }
            index = 0;
            foreach (var element in Elements("m_SerializableEdges"))
            {
                var (_, json) = Unpack(element, "edge", index++, null);
                document.AddReadEdge(new GraphEdge(ReadEnd(json, "m_OutputSlot"), ReadEnd(json, "m_InputSlot"), json, element));
            }

            var master = JsonRead.String(root, "m_ActiveOutputNodeGuidSerialized", null);
            document.MasterNode = string.IsNullOrEmpty(master)
                ? document.nodes.Find(n => n.Kind == NodeKind.Master)
                : document.FindNode(master!);
            if (!string.IsNullOrEmpty(master) && document.MasterNode == null)
                document.Fail(null, $"\"m_ActiveOutputNodeGuidSerialized\" points at {master}, which is not a node of the graph");
            document.OutputNode = document.nodes.Find(n => n.Kind == NodeKind.SubGraphOutput);
            CheckReferences();
        }

        private void CheckReferences()
        {
            var document = Document;
            CheckEdges();
            foreach (var node in document.nodes)
            {
                var property = node.PropertyId;
                if (property != null && document.FindInput(property) == null) document.Fail(node.Id, $"the property node reads property {property}, which is not on the blackboard");
            }
        }

        private void ReadInputs(string key, ShaderInputKind kind, List<ShaderInput> into)
        {
            int index = 0;
            foreach (var element in Elements(key))
            {
                var (type, json) = Unpack(element, kind == ShaderInputKind.Property ? "property" : "keyword", index, null);
                var guid = JsonRead.Object(json, "m_Guid", null);
                var id = guid == null ? null : JsonRead.String(guid, "m_GuidSerialized", null);
                var input = new ShaderInput(Document, json, string.IsNullOrEmpty(id) ? $"{key}/{index}" : id!, type, kind) { Element = element };
                Document.Register(input);
                into.Add(input);
                index++;
            }
        }

        private IEnumerable<JsonObject> Elements(string key) => Elements(root, key, null);

        private static IEnumerable<JsonObject> Elements(JsonObject owner, string key, string? ownerId)
        {
            foreach (var item in JsonRead.Array(owner, key, ownerId)?.Items ?? Array.Empty<JsonNode>())
                yield return item as JsonObject ?? throw item.Error($"expected an entry of \"{key}\" to be a serialized element {{\"typeInfo\": ..., \"JSONnodeData\": ...}}, found {item.KindName}", ownerId);
        }

        /// <summary>The type name and parsed JSON of serialized element <paramref name="index"/> of the kind named (of node <paramref name="owner"/>).</summary>
        private (string Type, JsonObject Json) Unpack(JsonObject element, string kind, int index, string? owner)
        {
            string What() => owner == null ? $"{kind} {index}" : $"{kind} {index} of node {owner}";
            var typeInfo = JsonRead.Object(element, "typeInfo", owner) ?? throw element.Error($"expected {What()} to have \"typeInfo\"", owner);
            var type = JsonRead.String(typeInfo, "fullName", owner);
            if (string.IsNullOrEmpty(type)) throw typeInfo.Error($"expected \"typeInfo\" of {What()} to have a non-empty \"fullName\"", owner);
            var data = element["JSONnodeData"] ?? throw element.Error($"expected {What()} ({type}) to have \"JSONnodeData\"", owner);
            var holder = data as JsonString ?? throw data.Error($"expected \"JSONnodeData\" of {What()} ({type}) to be a string holding JSON, found {data.KindName}", owner);
            var tree = JsonParser.ParseNested(holder, "the JSON of a serialized element", names);
            return (type!, tree as JsonObject ?? throw holder.Error($"expected \"JSONnodeData\" of {What()} ({type}) to hold a JSON object, found {tree.KindName}", owner));
        }

        private static SlotReference ReadEnd(JsonObject edge, string key)
        {
            var end = JsonRead.Object(edge, key, null) ?? throw edge.Error($"expected the edge to have \"{key}\"");
            var slot = JsonRead.Int32(end, "m_SlotId", null) ?? throw end.Error($"expected \"{key}\" of the edge to have an integer \"m_SlotId\"");
            var node = JsonRead.String(end, "m_NodeGUIDSerialized", null) ?? throw end.Error($"expected \"{key}\" of the edge to have \"m_NodeGUIDSerialized\"");
            return new SlotReference(node, slot);
        }

        public override void Write(StringBuilder builder)
        {
            builder.Append(prefix);
            JsonPrinter.Append(builder, root, 0, newline);
            builder.Append(suffix);
        }

        public override GraphEdge AddEdge(SlotReference output, SlotReference input)
        {
            var json = new JsonObject().Set("m_OutputSlot", End(output)).Set("m_InputSlot", End(input));
            var holder = new JsonString("");
            holder.SetNested(json);
            var element = new JsonObject()
                .Set("typeInfo", new JsonObject().Set("fullName", new JsonString(EdgeType)))
                .Set("JSONnodeData", holder);
            List("m_SerializableEdges").Add(element);
            return new GraphEdge(output, input, json, element);
        }

        public override void RemoveEdge(GraphEdge edge) => RemoveItem(List("m_SerializableEdges"), edge.Element!);

        public override void RemoveNodes(IReadOnlyCollection<GraphNode> nodes)
        {
            foreach (var node in nodes)
            {
                RemoveItem(List("m_SerializableNodes"), node.Element!);
                if ((root["m_ActiveOutputNodeGuidSerialized"] as JsonString)?.Value == node.Id) root.Set("m_ActiveOutputNodeGuidSerialized", new JsonString(""));
            }
        }

        // Legacy Shader Graph kept edges in the order they were made.
        public override void SortEdges(List<GraphEdge> edges) { }

        private JsonArray List(string key)
        {
            if (root[key] is JsonArray list) return list;
            list = new JsonArray();
            root.Set(key, list);
            return list;
        }

        private static JsonObject End(SlotReference end) => new JsonObject()
            .Set("m_SlotId", JsonNumber.FromInteger(end.SlotId))
            .Set("m_NodeGUIDSerialized", new JsonString(end.NodeId));
    }
}
