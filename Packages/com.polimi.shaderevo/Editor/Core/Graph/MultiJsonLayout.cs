#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// The multi-JSON format (Shader Graph 10+): the root <c>GraphData</c> object, then every other
    /// object on its own, each followed by a blank line; objects refer to each other by
    /// <c>{"m_Id": ...}</c>. Unchanged objects keep their exact text and the file keeps its order;
    /// once objects are added or removed the file is written in Unity's order (root first, then by id).
    /// </summary>
    internal sealed class MultiJsonLayout : DocumentLayout
    {
        private const string GraphDataType = "UnityEditor.ShaderGraph.GraphData";
        private readonly string prefix;
        private readonly List<Chunk> chunks = new List<Chunk>();
        private readonly Dictionary<string, Chunk> byId = new Dictionary<string, Chunk>(StringComparer.Ordinal);
        private readonly string newline;
        private readonly string separator;
        private string suffix = "";
        private bool reordered;
        private bool edgesSorted;

        public MultiJsonLayout(GraphDocument document, List<JsonSource> pieces, NameTable names, string prefix, JsonObject root, int afterRoot)
            : base(document)
        {
            this.prefix = prefix;
            newline = NewlineOf(pieces[0].Text);
            separator = newline + newline;
            chunks.Add(new Chunk(root));
            var gap = new StringBuilder();
            int piece = 0;
            int position = afterRoot;
            while (true)
            {
                var source = pieces[piece];
                string text = source.Text;
                int gapStart = position;
                while (position < text.Length && JsonParser.IsWhitespace(text[position])) position++;
                gap.Append(text, gapStart, position - gapStart);
                if (position < text.Length)
                {
                    // Unity ends every object at a blank line: a second object needs one before it.
                    bool afterBlankLine = gapStart == 0 || HasBlankLine(gap);
                    if (text[position] != '{' || !afterBlankLine)
                    {
                        var (line, column) = source.LineColumn(position);
                        throw new ShaderGraphFormatException(source.Origin, text[position] == '{'
                            ? "expected a blank line between two objects (Unity separates objects with one), found '{' on the next line"
                            : $"expected the next object ('{{') or the end of the file after an object, found '{text[position]}'", line, column);
                    }
                    chunks[chunks.Count - 1].Separator = gap.ToString();
                    gap.Clear();
                    var value = JsonParser.ParseNext(source, ref position, text.Length, "an object", names);
                    chunks.Add(new Chunk(value as JsonObject ?? throw value.Error("expected an object")));
                    continue;
                }
                if (++piece == pieces.Count) break;
                position = 0;
            }
            suffix = gap.ToString();
        }

        /// <summary>
        /// A layout for <paramref name="document"/> holding <paramref name="original"/>'s objects: deep
        /// copies of them (text spans kept) when <paramref name="clone"/>, else the very same trees.
        /// </summary>
        private MultiJsonLayout(GraphDocument document, MultiJsonLayout original, bool clone)
            : base(document)
        {
            prefix = original.prefix;
            newline = original.newline;
            separator = original.separator;
            suffix = original.suffix;
            reordered = original.reordered;
            edgesSorted = original.edgesSorted;
            foreach (var chunk in original.chunks) chunks.Add(new Chunk(clone ? (JsonObject)chunk.Json.Clone() : chunk.Json) { Separator = chunk.Separator });
        }

        /// <summary>The same objects for another document (see <see cref="GraphDocument.Copy"/>); call <see cref="Build"/> on it.</summary>
        public MultiJsonLayout CopyFor(GraphDocument document) => new MultiJsonLayout(document, this, true);

        /// <summary>
        /// What this layout is now, without copying its objects: once the JSON edits made since are
        /// undone (<see cref="JsonEditLog"/>), the function makes a layout for a new document over the
        /// same trees, as they were, to <see cref="Build"/> (see <see cref="GraphDocument.Checkpoint"/>).
        /// </summary>
        public override Func<GraphDocument, DocumentLayout> Snapshot()
        {
            var state = new MultiJsonLayout(Document, this, false);
            return document => new MultiJsonLayout(document, state, false);
        }

        private static bool HasBlankLine(StringBuilder gap)
        {
            for (int i = 0; i + 1 < gap.Length; i++)
                if (gap[i] == '\n' && (gap[i + 1] == '\n' || (gap[i + 1] == '\r' && i + 2 < gap.Length && gap[i + 2] == '\n'))) return true;
            return false;
        }

        public override void Build()
        {
            var document = Document;
            var root = chunks[0].Json;
            string rootId = JsonRead.String(root, "m_ObjectId", null) ?? "";
            string rootType = JsonRead.String(root, "m_Type", null) ?? GraphDataType;
            JsonRead.Int32(root, "m_SGVersion", rootId);
            chunks[0].Id = rootId;
            for (int i = 1; i < chunks.Count; i++)
            {
                var json = chunks[i].Json;
                var type = JsonRead.String(json, "m_Type", null);
                var id = JsonRead.String(json, "m_ObjectId", null);
                if (string.IsNullOrEmpty(type)) throw json.Error("expected every object after the first to have a non-empty \"m_Type\" (its C# type name)", id);
                if (string.IsNullOrEmpty(id)) throw json.Error($"expected the {type} object to have a non-empty \"m_ObjectId\"");
                JsonRead.Int32(json, "m_SGVersion", id);
                chunks[i].Id = id!;
                chunks[i].Type = type!;
                if (byId.ContainsKey(id!) || id == rootId)
                    document.diagnostics.Add(new GraphDiagnostic(DiagnosticSeverity.Error, id,
                        $"the id {id} is used by more than one object; Unity applies both to one object and keeps only one"));
                byId[id!] = chunks[i];
            }
            document.Root = new GraphObject(document, root, rootId, rootType);
            if (rootId.Length > 0) document.objects[rootId] = document.Root;

            foreach (var json in Owned(root, "m_Properties", "property"))
                document.properties.Add(Claim(new ShaderInput(document, json.Json, json.Id, json.Type, ShaderInputKind.Property)));
            foreach (var json in Owned(root, "m_Keywords", "keyword"))
                document.keywords.Add(Claim(new ShaderInput(document, json.Json, json.Id, json.Type, ShaderInputKind.Keyword)));
            foreach (var json in Owned(root, "m_Dropdowns", "dropdown"))
                document.dropdowns.Add(Claim(new ShaderInput(document, json.Json, json.Id, json.Type, ShaderInputKind.Dropdown)));
            foreach (var json in Owned(root, "m_CategoryData", "category"))
                document.categories.Add(Claim(new GraphCategory(document, json.Json, json.Id, json.Type)));
            foreach (var json in Owned(root, "m_Nodes", "node"))
            {
                var node = Claim(new GraphNode(document, json.Json, json.Id, json.Type));
                foreach (var slot in Owned(json.Json, "m_Slots", "slot"))
                    node.AddSlot(Claim(new GraphSlot(document, node, slot.Json, slot.Id, slot.Type)));
                document.nodes.Add(node);
            }
            foreach (var json in Owned(root, "m_GroupDatas", "group"))
                document.groups.Add(Claim(new GraphGroup(document, json.Json, json.Id, json.Type)));
            foreach (var json in Owned(root, "m_StickyNoteDatas", "sticky note"))
                document.stickyNotes.Add(Claim(new GraphStickyNote(document, json.Json, json.Id, json.Type)));
            foreach (var json in Owned(root, "m_ActiveTargets", "target"))
            {
                var target = Claim(new GraphTarget(document, json.Json, json.Id, json.Type));
                var subId = JsonRead.MemberReferenceId(json.Json, "m_ActiveSubTarget", json.Id);
                if (subId != null)
                {
                    var sub = Resolve(subId, "sub-target", json.Id);
                    if (sub != null) target.SubTarget = Claim(new GraphObject(document, sub.Json, sub.Id, sub.Type));
                }
                foreach (var data in Owned(json.Json, "m_Datas", "target data"))
                    target.AddData(Claim(new GraphObject(document, data.Json, data.Id, data.Type)));
                document.targets.Add(target);
            }
            foreach (var json in Owned(root, "m_SubDatas", "sub-data"))
                Claim(new GraphObject(document, json.Json, json.Id, json.Type));

            foreach (var item in JsonRead.Array(root, "m_Edges", rootId)?.Items ?? Array.Empty<JsonNode>())
                document.AddReadEdge(ReadEdge(item, rootId));
            document.VertexContext = ReadContext(root, "m_VertexContext", ShaderStage.Vertex, rootId);
            document.FragmentContext = ReadContext(root, "m_FragmentContext", ShaderStage.Fragment, rootId);
            var outputId = JsonRead.MemberReferenceId(root, "m_OutputNode", rootId);
            if (outputId != null)
            {
                document.OutputNode = document.FindNode(outputId);
                if (document.OutputNode == null) document.Fail(rootId, $"\"m_OutputNode\" points at {outputId}, which is not a node of the graph");
            }

            for (int i = 1; i < chunks.Count; i++)
            {
                var chunk = chunks[i];
                if (!chunk.Claimed && ReferenceEquals(byId[chunk.Id], chunk))
                    document.unownedObjects.Add(Claim(new GraphObject(document, chunk.Json, chunk.Id, chunk.Type)));
            }
            CheckReferences();
        }

        private void CheckReferences()
        {
            var document = Document;
            CheckEdges();
            foreach (var node in document.nodes)
            {
                var group = node.GroupId;
                if (group != null && !(document.FindObject(group) is GraphGroup)) document.Warn(node.Id, $"the node's group {group} is not in the graph; Unity ungroups it");
                var property = node.PropertyId;
                if (property != null && document.FindInput(property) == null) document.Fail(node.Id, $"the property node reads property {property}, which is not on the blackboard");
                var keyword = node.KeywordId;
                if (keyword != null && document.FindInput(keyword) == null) document.Fail(node.Id, $"the keyword node uses keyword {keyword}, which is not on the blackboard");
            }
            foreach (var category in document.categories)
                foreach (var child in category.ChildIds)
                    if (document.FindInput(child) == null) document.Warn(category.Id, $"the category lists input {child}, which is not on the blackboard");
        }

        private T Claim<T>(T obj) where T : GraphObject
        {
            if (byId.TryGetValue(obj.Id, out var chunk)) chunk.Claimed = true;
            Document.Register(obj);
            return obj;
        }

        private IEnumerable<Chunk> Owned(JsonObject owner, string key, string what)
        {
            string ownerId = JsonRead.String(owner, "m_ObjectId", null) ?? "";
            var list = JsonRead.Array(owner, key, ownerId);
            if (list == null) yield break;
            foreach (var item in list.Items)
            {
                var id = JsonRead.ReferenceId(item, key, ownerId);
                if (id == null) continue;
                var chunk = Resolve(id, what, ownerId);
                if (chunk == null || chunk.Claimed) continue;
                yield return chunk;
            }
        }

        private Chunk? Resolve(string id, string what, string ownerId)
        {
            if (byId.TryGetValue(id, out var chunk)) return chunk;
            Document.Fail(ownerId, $"the {what} {id} is listed but not in the file; Unity logs it as missing and leaves it out");
            return null;
        }

        private GraphEdge ReadEdge(JsonNode item, string rootId)
        {
            var json = item as JsonObject ?? throw item.Error("expected an entry of \"m_Edges\" to be an edge object", rootId);
            return new GraphEdge(ReadSlotReference(json, "m_OutputSlot", rootId), ReadSlotReference(json, "m_InputSlot", rootId), json, null);
        }

        private static SlotReference ReadSlotReference(JsonObject edge, string key, string rootId)
        {
            var end = JsonRead.Object(edge, key, rootId) ?? throw edge.Error($"expected the edge to have \"{key}\"", rootId);
            var nodeRef = end["m_Node"] ?? throw end.Error($"expected \"{key}\" of the edge to have \"m_Node\"", rootId);
            var nodeId = JsonRead.ReferenceId(nodeRef, "m_Node", rootId) ?? "";
            var slotId = JsonRead.Int32(end, "m_SlotId", rootId) ?? throw end.Error($"expected \"{key}\" of the edge to have an integer \"m_SlotId\"", rootId);
            return new SlotReference(nodeId, slotId);
        }

        private GraphContext? ReadContext(JsonObject root, string key, ShaderStage stage, string rootId)
        {
            var json = JsonRead.Object(root, key, rootId);
            if (json == null) return null;
            var context = new GraphContext(stage, json);
            foreach (var item in JsonRead.Array(json, "m_Blocks", rootId)?.Items ?? Array.Empty<JsonNode>())
            {
                var id = JsonRead.ReferenceId(item, "m_Blocks", rootId);
                if (id == null) continue;
                var block = Document.FindNode(id);
                if (block == null) Document.Fail(rootId, $"{key} lists block {id}, which is not a node of the graph; Unity drops it");
                else context.AddBlock(block);
            }
            return context;
        }

        public override void Write(StringBuilder builder)
        {
            builder.Append(prefix);
            IList<Chunk> order = chunks;
            if (reordered)
            {
                var sorted = new List<Chunk>(chunks.GetRange(1, chunks.Count - 1));
                sorted.Sort((a, b) => string.CompareOrdinal(a.Id, b.Id));
                sorted.Insert(0, chunks[0]);
                order = sorted;
            }
            for (int i = 0; i < order.Count; i++)
            {
                JsonPrinter.Append(builder, order[i].Json, 0, newline);
                if (i + 1 == order.Count) builder.Append(suffix);
                else builder.Append(reordered || order[i].Separator == null ? separator : order[i].Separator);
            }
        }

        // ---- edits ----

        public GraphNode AddNode(NodeSpec spec)
        {
            var document = Document;
            GraphContext? context = null;
            if (spec.BlockStage is ShaderStage blockStage)
                context = (blockStage == ShaderStage.Vertex ? document.VertexContext : document.FragmentContext)
                    ?? throw new InvalidOperationException($"{document.FilePath} has no {blockStage} context to add the block to.");
            string id = document.NewObjectId();
            var slotRefs = new JsonArray();
            var slotJsons = new List<(JsonObject Json, string Id, SlotSpec Spec)>();
            foreach (var slot in spec.Slots)
            {
                string slotId = document.NewObjectId();
                slotRefs.Add(MultiJsonObjects.Reference(slotId));
                slotJsons.Add((SlotJson(slot, slotId), slotId, slot));
            }
            var node = MultiJsonObjects.Header(spec.TypeName, id, spec.SgVersion ?? SgVersions.Latest(spec.TypeName));
            node.Set("m_Group", MultiJsonObjects.Reference(""));
            node.Set("m_Name", new JsonString(spec.Name));
            var rect = new JsonObject()
                .Set("serializedVersion", new JsonString("2"))
                .Set("x", JsonNumber.FromFloat(spec.X))
                .Set("y", JsonNumber.FromFloat(spec.Y))
                .Set("width", JsonNumber.FromFloat(spec.Width))
                .Set("height", JsonNumber.FromFloat(spec.Height));
            node.Set("m_DrawState", new JsonObject().Set("m_Expanded", JsonLiteral.FromBoolean(true)).Set("m_Position", rect));
            node.Set("m_Slots", slotRefs);
            var synonyms = new JsonArray();
            foreach (var synonym in spec.Synonyms) synonyms.Add(new JsonString(synonym));
            node.Set("synonyms", synonyms);
            node.Set("m_Precision", JsonNumber.FromInteger(spec.Precision));
            node.Set("m_PreviewExpanded", JsonLiteral.FromBoolean(spec.PreviewExpanded));
            node.Set("m_DismissedVersion", JsonNumber.FromInteger(0));
            node.Set("m_PreviewMode", JsonNumber.FromInteger(spec.PreviewMode));
            node.Set("m_CustomColors", new JsonObject().Set("m_SerializableColors", new JsonArray()));
            foreach (var setting in spec.Settings) node.Set(setting.Key, setting.Value.Clone());

            var model = new GraphNode(document, node, id, spec.TypeName);
            foreach (var slot in slotJsons)
            {
                AddChunk(slot.Json, slot.Id, slot.Spec.TypeName);
                model.AddSlot(new GraphSlot(document, model, slot.Json, slot.Id, slot.Spec.TypeName));
            }
            AddChunk(node, id, spec.TypeName);
            RootList("m_Nodes").Add(MultiJsonObjects.Reference(id));
            if (context != null)
            {
                (context.Json["m_Blocks"] as JsonArray ?? SetArray(context.Json, "m_Blocks")).Add(MultiJsonObjects.Reference(id));
                context.AddBlock(model);
            }
            return model;
        }

        /// <summary>
        /// Gives <paramref name="node"/> exactly the slots <paramref name="specs"/> describe, as Unity does
        /// when it rebuilds a node's slots from code on load: a slot with the same id and class keeps
        /// its object and value, with its name and default refreshed; one of another class is
        /// replaced by a new object that takes over the value when its shape fits; missing slots are
        /// added and the rest removed. Returns the node's slots in order.
        /// </summary>
        public List<GraphSlot> SetSlots(GraphNode node, IReadOnlyList<SlotSpec> specs)
        {
            var document = Document;
            var old = new List<GraphSlot>(node.Slots);
            var result = new List<GraphSlot>();
            var references = new JsonArray();
            foreach (var spec in specs)
            {
                var existing = old.Find(s => s.SlotId == spec.SlotId);
                if (existing != null) old.Remove(existing);
                if (existing != null && existing.TypeName == spec.TypeName)
                {
                    if (existing.DisplayName != spec.DisplayName) existing.Json.Set("m_DisplayName", new JsonString(spec.DisplayName));
                    foreach (var field in spec.Fields)
                        if (field.Key == "m_DefaultValue" && existing.Json["m_DefaultValue"]?.ToString() != field.Value.ToString())
                            existing.Json.Set("m_DefaultValue", field.Value.Clone());
                    references.Add(MultiJsonObjects.Reference(existing.Id));
                    result.Add(existing);
                    continue;
                }
                string slotId = document.NewObjectId();
                var json = SlotJson(spec, slotId);
                if (existing?.Value != null && json["m_Value"] is JsonNode fresh && SameShape(existing.Value, fresh))
                    json.Set("m_Value", existing.Value.Clone());
                if (existing != null) chunks.RemoveAll(c => c.Id == existing.Id);
                AddChunk(json, slotId, spec.TypeName);
                references.Add(MultiJsonObjects.Reference(slotId));
                result.Add(new GraphSlot(document, node, json, slotId, spec.TypeName));
            }
            foreach (var removed in old) chunks.RemoveAll(c => c.Id == removed.Id);
            if (old.Count > 0) reordered = true;
            if ((node.Json["m_Slots"] as JsonArray)?.ToString() != references.ToString()) node.Json.Set("m_Slots", references);
            return result;
        }

        private static bool SameShape(JsonNode a, JsonNode b)
        {
            if (a.Kind != b.Kind && !(IsBoolean(a) && IsBoolean(b))) return false;
            if (!(a is JsonObject x) || !(b is JsonObject y)) return true;
            if (x.Count != y.Count) return false;
            for (int i = 0; i < x.Count; i++)
                if (x.Members[i].Key != y.Members[i].Key) return false;
            return true;
        }

        private static bool IsBoolean(JsonNode node) => node.Kind == JsonKind.True || node.Kind == JsonKind.False;

        private static JsonObject SlotJson(SlotSpec slot, string slotId)
        {
            var json = MultiJsonObjects.Header(slot.TypeName, slotId, 0);
            json.Set("m_Id", JsonNumber.FromInteger(slot.SlotId));
            json.Set("m_DisplayName", new JsonString(slot.DisplayName));
            json.Set("m_SlotType", JsonNumber.FromInteger((int)slot.Direction));
            json.Set("m_Hidden", JsonLiteral.FromBoolean(slot.Hidden));
            json.Set("m_ShaderOutputName", new JsonString(slot.ShaderOutputName));
            json.Set("m_StageCapability", JsonNumber.FromInteger((int)slot.Stage));
            foreach (var field in slot.Fields) json.Set(field.Key, field.Value.Clone());
            return json;
        }

        public ShaderInput AddProperty(PropertySpec spec, string referenceName)
        {
            var document = Document;
            string id = document.NewObjectId();
            var json = MultiJsonObjects.Header(spec.TypeName, id, SgVersions.Latest(spec.TypeName));
            json.Set("m_Guid", new JsonObject().Set("m_GuidSerialized", new JsonString(document.NewGuid())));
            json.Set("m_Name", new JsonString(spec.DisplayName));
            json.Set("m_DefaultRefNameVersion", JsonNumber.FromInteger(1));
            json.Set("m_RefNameGeneratedByDisplayName", new JsonString(spec.DisplayName));
            json.Set("m_DefaultReferenceName", new JsonString(referenceName));
            json.Set("m_OverrideReferenceName", new JsonString(""));
            json.Set("m_GeneratePropertyBlock", JsonLiteral.FromBoolean(spec.Exposed));
            json.Set("m_UseCustomSlotLabel", JsonLiteral.FromBoolean(false));
            json.Set("m_CustomSlotLabel", new JsonString(""));
            json.Set("m_DismissedVersion", JsonNumber.FromInteger(0));
            json.Set("m_Precision", JsonNumber.FromInteger(0));
            json.Set("overrideHLSLDeclaration", JsonLiteral.FromBoolean(false));
            json.Set("hlslDeclarationOverride", JsonNumber.FromInteger(spec.HlslDeclarationOverride));
            json.Set("m_Hidden", JsonLiteral.FromBoolean(false));
            json.Set("m_Value", spec.Value.Clone());
            foreach (var field in spec.Fields) json.Set(field.Key, field.Value.Clone());
            AddChunk(json, id, spec.TypeName);
            RootList("m_Properties").Add(MultiJsonObjects.Reference(id));
            AddToDefaultCategory(id);
            return new ShaderInput(document, json, id, spec.TypeName, ShaderInputKind.Property);
        }

        /// <summary>A copy of another graph's blackboard input under fresh ids, listed where its kind goes and in the default category.</summary>
        public ShaderInput CopyInput(ShaderInput source)
        {
            var document = Document;
            string id = document.NewObjectId();
            var json = (JsonObject)source.Json.Clone();
            json.Set("m_ObjectId", new JsonString(id));
            if (json["m_Guid"] is JsonObject)
                json.Set("m_Guid", new JsonObject().Set("m_GuidSerialized", new JsonString(document.NewGuid())));
            AddChunk(json, id, source.TypeName);
            string list = source.Kind == ShaderInputKind.Keyword ? "m_Keywords" : source.Kind == ShaderInputKind.Dropdown ? "m_Dropdowns" : "m_Properties";
            RootList(list).Add(MultiJsonObjects.Reference(id));
            AddToDefaultCategory(id);
            return new ShaderInput(document, json, id, source.TypeName, source.Kind);
        }

        /// <summary>Lists <paramref name="id"/> (a blackboard input) in the default category, made when the graph has none.</summary>
        public void AddToDefaultCategory(string id)
        {
            var document = Document;
            if (chunks[0].Json["m_CategoryData"] is JsonArray categoryList)
            {
                var category = document.categories.Find(c => c.Name.Length == 0);
                if (category == null)
                {
                    string categoryId = document.NewObjectId();
                    const string categoryType = "UnityEditor.ShaderGraph.CategoryData";
                    var categoryJson = MultiJsonObjects.Header(categoryType, categoryId, 0)
                        .Set("m_Name", new JsonString(""))
                        .Set("m_ChildObjectList", new JsonArray());
                    AddChunk(categoryJson, categoryId, categoryType);
                    categoryList.Add(MultiJsonObjects.Reference(categoryId));
                    category = new GraphCategory(document, categoryJson, categoryId, categoryType);
                    document.Register(category);
                    document.categories.Add(category);
                }
                (category.Json["m_ChildObjectList"] as JsonArray ?? SetArray(category.Json, "m_ChildObjectList")).Add(MultiJsonObjects.Reference(id));
            }
        }

        public override GraphEdge AddEdge(SlotReference output, SlotReference input)
        {
            var json = new JsonObject()
                .Set("m_OutputSlot", EdgeEnd(output))
                .Set("m_InputSlot", EdgeEnd(input));
            RootList("m_Edges").Add(json);
            return new GraphEdge(output, input, json, null);
        }

        public override void RemoveEdge(GraphEdge edge) => RemoveItem(RootList("m_Edges"), edge.Json);

        public override void RemoveNodes(IReadOnlyCollection<GraphNode> nodes)
        {
            // One pass over the lists and chunks for all the nodes: removing a subtree node by node was quadratic.
            var ids = new HashSet<string>(StringComparer.Ordinal);
            foreach (var node in nodes) ids.Add(node.Id);
            RemoveReferences(RootList("m_Nodes"), ids);
            foreach (var context in new[] { Document.VertexContext, Document.FragmentContext })
                if (context?.Json["m_Blocks"] is JsonArray blocks) RemoveReferences(blocks, ids);
            var root = chunks[0].Json;
            if (JsonRead.MemberReferenceId(root, "m_OutputNode", null) is string output && ids.Contains(output)) root.Set("m_OutputNode", MultiJsonObjects.Reference(""));
            var gone = new HashSet<string>(ids, StringComparer.Ordinal);
            foreach (var node in nodes)
                foreach (var slot in node.Slots) gone.Add(slot.Id);
            chunks.RemoveAll(c => gone.Contains(c.Id));
            reordered = true;
        }

        public override void SortEdges(List<GraphEdge> edges)
        {
            // After a first full sort only the edge just added (the last of both lists) is out of place.
            var list = RootList("m_Edges");
            if (edgesSorted && edges.Count > 0 && list.Count == edges.Count && ReferenceEquals(list[list.Count - 1], edges[edges.Count - 1].Json))
            {
                var added = edges[edges.Count - 1];
                int low = 0, high = edges.Count - 1;
                while (low < high)
                {
                    int middle = (low + high) / 2;
                    if (CompareEdges(edges[middle], added) <= 0) low = middle + 1;
                    else high = middle;
                }
                if (low == edges.Count - 1) return;
                edges.RemoveAt(edges.Count - 1);
                edges.Insert(low, added);
                list.RemoveAt(list.Count - 1);
                list.Insert(low, added.Json);
                return;
            }
            edgesSorted = true;
            edges.Sort(CompareEdges);
            var position = new Dictionary<JsonObject, int>();
            for (int i = 0; i < edges.Count; i++) position[edges[i].Json] = i;
            list.Sort((a, b) =>
                position.TryGetValue((JsonObject)a, out int x) && position.TryGetValue((JsonObject)b, out int y) ? x.CompareTo(y) : 0);
        }

        /// <summary>Unity's save order: output node id, output slot id, input node id, input slot id.</summary>
        private static int CompareEdges(GraphEdge a, GraphEdge b)
        {
            int c = string.CompareOrdinal(a.Output.NodeId, b.Output.NodeId);
            if (c == 0) c = a.Output.SlotId.CompareTo(b.Output.SlotId);
            if (c == 0) c = string.CompareOrdinal(a.Input.NodeId, b.Input.NodeId);
            if (c == 0) c = a.Input.SlotId.CompareTo(b.Input.SlotId);
            return c;
        }

        private void AddChunk(JsonObject json, string id, string type)
        {
            chunks.Add(new Chunk(json) { Id = id, Type = type, Claimed = true });
            reordered = true;
        }

        private JsonArray RootList(string key) => chunks[0].Json[key] as JsonArray ?? SetArray(chunks[0].Json, key);

        private static JsonArray SetArray(JsonObject owner, string key)
        {
            var array = new JsonArray();
            owner.Set(key, array);
            return array;
        }

        private static JsonObject EdgeEnd(SlotReference end) => new JsonObject()
            .Set("m_Node", MultiJsonObjects.Reference(end.NodeId))
            .Set("m_SlotId", JsonNumber.FromInteger(end.SlotId));

        private static void RemoveReferences(JsonArray list, HashSet<string> ids)
        {
            for (int i = list.Count - 1; i >= 0; i--)
                if (list[i] is JsonObject reference && reference["m_Id"] is JsonString id && ids.Contains(id.Value)) list.RemoveAt(i);
        }

        private sealed class Chunk
        {
            public Chunk(JsonObject json) => Json = json;

            public JsonObject Json { get; }

            public string Id { get; set; } = "";

            public string Type { get; set; } = "";

            /// <summary>The text between this object and the next one (null for new objects).</summary>
            public string? Separator { get; set; }

            public bool Claimed { get; set; }
        }
    }
}
