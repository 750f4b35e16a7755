#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// A Shader Graph file (<c>.shadergraph</c> or <c>.shadersubgraph</c>, legacy or multi-JSON) as an
    /// object model: nodes with slots and settings, edges, blackboard inputs, categories, groups,
    /// sticky notes, targets, the master stack and its blocks. The model is a view over a lossless
    /// JSON tree, so an unchanged document writes back byte for byte and an edited one re-serializes
    /// only the objects it touched. Edits go through this class, which keeps every list, reference
    /// and context consistent.
    /// </summary>
    public sealed class GraphDocument
    {
        /// <summary>The all-zero GUID legacy files use for "none".</summary>
        public const string EmptyGuid = "00000000-0000-0000-0000-000000000000";

        internal readonly List<GraphNode> nodes = new List<GraphNode>();
        internal readonly List<GraphEdge> edges = new List<GraphEdge>();
        private readonly EdgeIndex edgeIndex;
        internal readonly List<ShaderInput> properties = new List<ShaderInput>();
        internal readonly List<ShaderInput> keywords = new List<ShaderInput>();
        internal readonly List<ShaderInput> dropdowns = new List<ShaderInput>();
        internal readonly List<GraphCategory> categories = new List<GraphCategory>();
        internal readonly List<GraphGroup> groups = new List<GraphGroup>();
        internal readonly List<GraphStickyNote> stickyNotes = new List<GraphStickyNote>();
        internal readonly List<GraphTarget> targets = new List<GraphTarget>();
        internal readonly List<GraphObject> unownedObjects = new List<GraphObject>();
        internal readonly List<GraphDiagnostic> diagnostics = new List<GraphDiagnostic>();
        internal readonly Dictionary<string, GraphObject> objects = new Dictionary<string, GraphObject>(StringComparer.Ordinal);
        private readonly DocumentLayout layout;
        private readonly bool byteOrderMark;
        private IIdSource? ids;
        private readonly HashSet<string> issued = new HashSet<string>(StringComparer.Ordinal);

        private GraphDocument(string path, bool byteOrderMark, DocumentFormat format, Func<GraphDocument, DocumentLayout> makeLayout)
        {
            FilePath = path;
            this.byteOrderMark = byteOrderMark;
            Format = format;
            edgeIndex = new EdgeIndex(edges);
            layout = makeLayout(this);
        }

        /// <summary>The file the document was read from (used in every error message).</summary>
        public string FilePath { get; }

        /// <summary>Legacy or multi-JSON.</summary>
        public DocumentFormat Format { get; }

        /// <summary>True for a sub-graph (<c>.shadersubgraph</c>, or a graph whose output is a sub-graph output node).</summary>
        public bool IsSubGraph =>
            FilePath.EndsWith(".shadersubgraph", StringComparison.OrdinalIgnoreCase)
            || nodes.Exists(n => n.Kind == NodeKind.SubGraphOutput);

        /// <summary>The root object (<c>GraphData</c>; in legacy files the whole graph object).</summary>
        public GraphObject Root { get; internal set; } = null!;

        /// <summary>All nodes, in the order the graph lists them (block nodes included).</summary>
        public IReadOnlyList<GraphNode> Nodes => nodes;

        /// <summary>All edges, in file order.</summary>
        public IReadOnlyList<GraphEdge> Edges => edges;

        /// <summary>Blackboard properties in blackboard order.</summary>
        public IReadOnlyList<ShaderInput> Properties => properties;

        /// <summary>Shader keywords.</summary>
        public IReadOnlyList<ShaderInput> Keywords => keywords;

        /// <summary>Sub-graph dropdowns.</summary>
        public IReadOnlyList<ShaderInput> Dropdowns => dropdowns;

        /// <summary>Blackboard categories (Shader Graph 12+).</summary>
        public IReadOnlyList<GraphCategory> Categories => categories;

        /// <summary>Node groups.</summary>
        public IReadOnlyList<GraphGroup> Groups => groups;

        /// <summary>Sticky notes.</summary>
        public IReadOnlyList<GraphStickyNote> StickyNotes => stickyNotes;

        /// <summary>Active targets (multi-JSON); empty for legacy files and sub-graphs.</summary>
        public IReadOnlyList<GraphTarget> Targets => targets;

        /// <summary>The vertex context of the master stack (multi-JSON), or null.</summary>
        public GraphContext? VertexContext { get; internal set; }

        /// <summary>The fragment context of the master stack (multi-JSON), or null.</summary>
        public GraphContext? FragmentContext { get; internal set; }

        /// <summary>The legacy active master node, or null.</summary>
        public GraphNode? MasterNode { get; internal set; }

        /// <summary>The sub-graph output node (<c>m_OutputNode</c>), or null.</summary>
        public GraphNode? OutputNode { get; internal set; }

        /// <summary>Objects in the file that no list of the graph owns; Unity keeps them, and so does the writer.</summary>
        public IReadOnlyList<GraphObject> UnownedObjects => unownedObjects;

        /// <summary>
        /// Problems found while reading. Unity loads such files but silently repairs them (drops orphan
        /// edges, missing objects, one of two objects sharing an id), changing the shader: those are
        /// errors. A node in a missing group and a category listing a missing input are warnings.
        /// </summary>
        public IReadOnlyList<GraphDiagnostic> Diagnostics => diagnostics;

        /// <summary>Where new ids come from; set a seeded source for reproducible edits.</summary>
        public IIdSource Ids
        {
            // Created on first use (most documents are only read), seeded from the document's own
            // identity so that edits reproduce even when no source is injected.
            get => ids ??= new SeededIdSource(StableHash(Root.Id + "\n" + FilePath));
            set => ids = value ?? throw new ArgumentNullException(nameof(value));
        }

        /// <summary>
        /// The shader's outputs in either format: the blocks of the vertex and fragment contexts, or
        /// the input slots of the legacy master node.
        /// </summary>
        public IReadOnlyList<OutputBlock> OutputBlocks
        {
            get
            {
                var result = new List<OutputBlock>();
                foreach (var context in new[] { VertexContext, FragmentContext })
                {
                    if (context == null) continue;
                    foreach (var block in context.Blocks)
                    {
                        var slot = block.FindSlot(0);
                        if (slot != null) result.Add(new OutputBlock(context.Stage, block.BlockDescriptor ?? block.Name, block, slot));
                    }
                }
                if (MasterNode != null)
                {
                    foreach (var slot in MasterNode.Slots)
                    {
                        if (slot.Direction != SlotDirection.Input) continue;
                        var stage = slot.Stage == StageCapability.Vertex ? ShaderStage.Vertex : ShaderStage.Fragment;
                        result.Add(new OutputBlock(stage, slot.ShaderOutputName.Length > 0 ? slot.ShaderOutputName : slot.DisplayName, MasterNode, slot));
                    }
                }
                return result;
            }
        }

        /// <summary>Lit, unlit or other: from the targets' sub-targets, or the legacy master node's type.</summary>
        public ShadingModel Shading
        {
            get
            {
                if (MasterNode != null) return GraphTarget.ShadingOf(MasterNode.ShortTypeName);
                foreach (var target in targets)
                    if (target.Shading != ShadingModel.Other) return target.Shading;
                return ShadingModel.Other;
            }
        }

        /// <summary>Every object of the document that has an id (nodes, slots, inputs, targets, unowned objects, ...).</summary>
        public IEnumerable<GraphObject> AllObjects => objects.Values;

        /// <summary>The object with id <paramref name="id"/> (node, slot, input, group, target, ...), or null.</summary>
        public GraphObject? FindObject(string id) => objects.TryGetValue(id, out var found) ? found : null;

        /// <summary>The node with id <paramref name="id"/>, or null.</summary>
        public GraphNode? FindNode(string id) => FindObject(id) as GraphNode;

        /// <summary>The slot addressed by <paramref name="reference"/>, or null.</summary>
        public GraphSlot? FindSlot(SlotReference reference) => FindNode(reference.NodeId)?.FindSlot(reference.SlotId);

        /// <summary>The blackboard input with id <paramref name="id"/> (legacy: its GUID), or null.</summary>
        public ShaderInput? FindInput(string id) => FindObject(id) as ShaderInput;

        /// <summary>The edge feeding input slot <paramref name="input"/>, or null.</summary>
        public GraphEdge? EdgeInto(SlotReference input) => edgeIndex.Into(input);

        /// <summary>Adds an edge read from the file (layouts only).</summary>
        internal void AddReadEdge(GraphEdge edge)
        {
            edges.Add(edge);
            edgeIndex.Reset();
        }

        /// <summary>Edges leaving output slot <paramref name="output"/>.</summary>
        public IReadOnlyList<GraphEdge> EdgesFrom(SlotReference output) => edges.FindAll(e => e.Output.Equals(output));

        // ---- reading ----

        /// <summary>Reads a file. Bad input gives a <see cref="ShaderGraphFormatException"/> naming the file and the place.</summary>
        public static GraphDocument Load(string path)
        {
            byte[] bytes;
            try
            {
                bytes = File.ReadAllBytes(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is NotSupportedException || e is ArgumentException)
            {
                throw new ShaderGraphFormatException(path, "cannot be read: " + e.Message, inner: e);
            }
            return FromBytes(bytes, path);
        }

        /// <summary>Reads a file's bytes; <paramref name="path"/> names it in errors and tells graphs from sub-graphs.</summary>
        public static GraphDocument FromBytes(byte[] bytes, string path)
        {
            int start = ShaderGraphText.ContentStart(bytes, path, out bool bom);
            return Parse(TextSegments.FromBytes(bytes, start, path), path, bom);
        }

        /// <summary>Reads a document from text (without a byte order mark).</summary>
        public static GraphDocument Parse(string text, string path) => Parse(TextSegments.FromText(text, path), path, false);

        private static GraphDocument Parse(List<JsonSource> pieces, string path, bool bom)
        {
            var leading = new StringBuilder();
            while (pieces.Count > 1 && pieces[0].Text.Trim(' ', '\n', '\r', '\t').Length == 0)
            {
                // Blank lines before the first object: Unity's reader skips ahead to the first '{'.
                leading.Append(pieces[0].Text);
                pieces.RemoveAt(0);
            }
            var source = pieces[0];
            string text = source.Text;
            var names = new NameTable();
            int position = 0;
            while (position < text.Length && JsonParser.IsWhitespace(text[position])) position++;
            if (position == text.Length && pieces.Count == 1 && leading.Length == 0)
                throw new ShaderGraphFormatException(path, text.Length == 0 ? "the file is empty: expected a Shader Graph document (a JSON object)" : "the file holds only whitespace: expected a Shader Graph document (a JSON object)", 1, 1);
            if (position == text.Length || text[position] != '{')
            {
                var (line, column) = source.LineColumn(position);
                throw new ShaderGraphFormatException(path, $"expected a Shader Graph document starting with '{{', found {(position == text.Length ? "a blank line" : "'" + Printable(text[position]) + "'")}", line, column);
            }
            string prefix = leading + text.Substring(0, position);
            var first = JsonParser.ParseNext(source, ref position, text.Length, "the graph object", names);
            var root = first as JsonObject ?? throw first.Error("expected the graph to be a JSON object");
            bool multi = root["m_Type"] != null || root["m_ObjectId"] != null || root["m_SGVersion"] != null;
            bool legacy = !multi && root["m_SerializableNodes"] != null;
            if (!multi && !legacy)
                throw root.Error("expected a Shader Graph document: the first object has neither \"m_Type\" (multi-JSON, Shader Graph 10+) nor \"m_SerializableNodes\" (legacy, Shader Graph 8 and older)");
            var document = legacy
                ? new GraphDocument(path, bom, DocumentFormat.Legacy, d => new LegacyLayout(d, pieces, prefix, root, position))
                : new GraphDocument(path, bom, DocumentFormat.MultiJson, d => new MultiJsonLayout(d, pieces, names, prefix, root, position));
            document.layout.Build();
            return document;
        }

        private static int StableHash(string text)
        {
            unchecked
            {
                int hash = (int)2166136261;
                foreach (char c in text) hash = (hash ^ c) * 16777619;
                return hash;
            }
        }

        private static string Printable(char c) => c < ' ' ? $"U+{(int)c:X4}" : c.ToString();

        /// <summary>
        /// A copy that is what reading this document's text again would give (same text, ids and
        /// diagnostics), made without reading: objects are cloned, their unchanged text kept. The
        /// copy has its own id source (set <see cref="Ids"/> for reproducible edits).
        /// </summary>
        public GraphDocument Copy()
        {
            if (!(layout is MultiJsonLayout multi)) return FromBytes(ToBytes(), FilePath);
            var copy = new GraphDocument(FilePath, byteOrderMark, Format, d => multi.CopyFor(d));
            copy.layout.Build();
            return copy;
        }

        /// <summary>
        /// Starts recording this thread's JSON edits so that the document can go back to how it is now
        /// (see <see cref="DocumentCheckpoint"/>); null for legacy documents, which are copied instead.
        /// </summary>
        internal DocumentCheckpoint? Checkpoint() => layout.Snapshot() is Func<GraphDocument, DocumentLayout> state ? new DocumentCheckpoint(this, state) : null;

        /// <summary>A new document of this file over <paramref name="makeLayout"/>'s objects, built as reading them would build it.</summary>
        internal GraphDocument Rebuilt(Func<GraphDocument, DocumentLayout> makeLayout)
        {
            var rebuilt = new GraphDocument(FilePath, byteOrderMark, Format, makeLayout);
            rebuilt.layout.Build();
            return rebuilt;
        }

        // ---- writing ----

        /// <summary>The document's text: identical to what was read for an unchanged document.</summary>
        public string ToText() => Print().ToString();

        /// <summary>The document's bytes (UTF-8, with the byte order mark the file had).</summary>
        /// <remarks>Encoded from the text's pieces: the whole text as one string would be a large object, each of which costs the collector a full collection.</remarks>
        public byte[] ToBytes() => ShaderGraphText.Encode(Print(), byteOrderMark);

        private StringBuilder Print()
        {
            var builder = new StringBuilder();
            layout.Write(builder);
            return builder;
        }

        /// <summary>Writes the document to <paramref name="path"/> atomically: a reader sees the old file or the new one, never a mix.</summary>
        public void Save(string path) => AtomicFile.WriteAllBytes(path, ToBytes());

        // ---- editing ----

        /// <summary>
        /// Adds a node with its slots (multi-JSON only: legacy graphs are upgraded before they are
        /// edited structurally). A block node also joins its context's stack.
        /// </summary>
        public GraphNode AddNode(NodeSpec spec)
        {
            if (spec == null) throw new ArgumentNullException(nameof(spec));
            var node = RequireMulti("add nodes").AddNode(spec);
            Register(node);
            foreach (var slot in node.Slots) Register(slot);
            nodes.Add(node);
            return node;
        }

        /// <summary>
        /// Rebuilds a node's slots to match <paramref name="slots"/>, the way Unity rebuilds them from
        /// the node's code on load (multi-JSON only): matching slots keep their object and value,
        /// retyped ones get a new object, missing ones are added, and slots not listed are removed
        /// together with their edges.
        /// </summary>
        public void SetSlots(GraphNode node, IReadOnlyList<SlotSpec> slots)
        {
            RequireOwn(node);
            var layout = RequireMulti("rebuild slots");
            foreach (var slot in node.Slots)
            {
                bool kept = false;
                foreach (var spec in slots) kept |= spec.SlotId == slot.SlotId;
                if (kept) continue;
                foreach (var edge in edges.FindAll(e => e.Input.Equals(slot.Reference) || e.Output.Equals(slot.Reference))) Disconnect(edge);
            }
            var before = new List<GraphSlot>(node.Slots);
            var after = layout.SetSlots(node, slots);
            foreach (var slot in before)
                if (!after.Contains(slot)) objects.Remove(slot.Id);
            foreach (var slot in after)
                if (!before.Contains(slot)) Register(slot);
            node.ReplaceSlotViews(after);
        }

        /// <summary>Removes a node, its slots, every edge touching it, and its place in a context's stack.</summary>
        public void RemoveNode(GraphNode node) => RemoveNodes(new[] { node });

        /// <summary>Removes nodes as <see cref="RemoveNode"/> does, all at once (a subtree costs what it holds, not that times the graph).</summary>
        public void RemoveNodes(IReadOnlyCollection<GraphNode> removed)
        {
            if (removed == null) throw new ArgumentNullException(nameof(removed));
            if (removed.Count == 0) return;
            var ids = new HashSet<string>(StringComparer.Ordinal);
            foreach (var node in removed)
            {
                RequireOwn(node);
                ids.Add(node.Id);
            }
            foreach (var edge in edges.FindAll(e => ids.Contains(e.Input.NodeId) || ids.Contains(e.Output.NodeId))) Disconnect(edge);
            layout.RemoveNodes(removed);
            foreach (var node in removed)
            {
                VertexContext?.RemoveBlock(node);
                FragmentContext?.RemoveBlock(node);
                if (ReferenceEquals(MasterNode, node)) MasterNode = null;
                if (ReferenceEquals(OutputNode, node)) OutputNode = null;
                objects.Remove(node.Id);
                foreach (var slot in node.Slots) objects.Remove(slot.Id);
            }
            var gone = new HashSet<GraphNode>(removed);
            nodes.RemoveAll(gone.Contains);
        }

        /// <summary>
        /// Connects an output slot to an input slot. An edge already feeding the input is replaced
        /// (an input takes one edge); an edge that would close a cycle is refused.
        /// </summary>
        public GraphEdge Connect(GraphSlot output, GraphSlot input)
        {
            RequireOwn(output.Node);
            RequireOwn(input.Node);
            if (output.Direction != SlotDirection.Output) throw new InvalidOperationException($"{output} is an input slot; an edge must start at an output.");
            if (input.Direction != SlotDirection.Input) throw new InvalidOperationException($"{input} is an output slot; an edge must end at an input.");
            if (ReferenceEquals(output.Node, input.Node) || Reaches(input.Node.Id, output.Node.Id))
                throw new InvalidOperationException($"Connecting {output} to {input} would make a cycle.");
            var existing = EdgeInto(input.Reference);
            if (existing != null)
            {
                if (existing.Output.Equals(output.Reference)) return existing;
                Disconnect(existing);
            }
            var edge = layout.AddEdge(output.Reference, input.Reference);
            edges.Add(edge);
            edgeIndex.Added(edge);
            layout.SortEdges(edges);
            return edge;
        }

        /// <summary>Removes the edge feeding <paramref name="input"/>; returns whether there was one.</summary>
        public bool Disconnect(GraphSlot input)
        {
            var edge = EdgeInto(input.Reference);
            if (edge == null) return false;
            Disconnect(edge);
            return true;
        }

        /// <summary>Removes an edge.</summary>
        public void Disconnect(GraphEdge edge)
        {
            if (!edges.Remove(edge)) throw new InvalidOperationException($"The edge {edge} is not in this document.");
            edgeIndex.Removed(edge);
            layout.RemoveEdge(edge);
        }

        /// <summary>
        /// Adds a blackboard property (multi-JSON only), listed in <c>m_Properties</c> and in the
        /// default category, with a reference name derived from its display name and unique in the graph.
        /// </summary>
        public ShaderInput AddProperty(PropertySpec spec)
        {
            if (spec == null) throw new ArgumentNullException(nameof(spec));
            var property = RequireMulti("add properties").AddProperty(spec, UniqueReferenceName(spec.DisplayName));
            Register(property);
            properties.Add(property);
            return property;
        }

        /// <summary>
        /// Adds a copy of <paramref name="source"/>, a property, keyword or dropdown of another graph
        /// (multi-JSON only), with fresh ids and everything else as it was, reference name included.
        /// </summary>
        /// <exception cref="InvalidOperationException">This graph already has an input with that reference name.</exception>
        public ShaderInput CopyInput(ShaderInput source)
        {
            if (source == null) throw new ArgumentNullException(nameof(source));
            var layoutOfThis = RequireMulti("add blackboard inputs");
            if (FindInputByReferenceName(source.ReferenceName) != null)
                throw new InvalidOperationException($"{FilePath} already has a blackboard input named {source.ReferenceName}.");
            var input = layoutOfThis.CopyInput(source);
            Register(input);
            (input.Kind == ShaderInputKind.Keyword ? keywords : input.Kind == ShaderInputKind.Dropdown ? dropdowns : properties).Add(input);
            return input;
        }

        /// <summary>The property, keyword or dropdown whose reference name is <paramref name="referenceName"/>, or null.</summary>
        public ShaderInput? FindInputByReferenceName(string referenceName) =>
            properties.Concat(keywords).Concat(dropdowns).FirstOrDefault(i => i.ReferenceName == referenceName);

        /// <summary>
        /// A new object id from <see cref="Ids"/> that no object of this document has or was given: an id
        /// source seeded as the one that made an object here would otherwise repeat its ids (breeding an
        /// offspring again with the seed that made it).
        /// </summary>
        internal string NewObjectId()
        {
            while (true)
            {
                string id = Ids.NewObjectId();
                if (!objects.ContainsKey(id) && issued.Add(id)) return id;
            }
        }

        /// <summary>A new blackboard GUID from <see cref="Ids"/> that no input of this document has or was given, for the same reason.</summary>
        internal string NewGuid()
        {
            while (true)
            {
                string guid = Ids.NewGuid();
                if (!properties.Concat(keywords).Concat(dropdowns).Any(i => i.Guid == guid) && issued.Add(guid)) return guid;
            }
        }

        internal void Register(GraphObject obj)
        {
            if (objects.ContainsKey(obj.Id))
                diagnostics.Add(new GraphDiagnostic(DiagnosticSeverity.Error, obj.Id,
                    $"the id {obj.Id} is used by more than one object; Unity keeps only the last one"));
            objects[obj.Id] = obj;
        }

        /// <summary>
        /// Lists every property, keyword and dropdown that no category lists in the default (unnamed)
        /// category, made when there is none, as Shader Graph's blackboard does when it opens a graph
        /// from before categories (multi-JSON with <c>m_CategoryData</c> only).
        /// </summary>
        public void CategorizeInputs()
        {
            var multi = RequireMulti("categorize inputs");
            var listed = new HashSet<string>(StringComparer.Ordinal);
            foreach (var category in categories) listed.UnionWith(category.ChildIds);
            foreach (var input in properties.Concat(keywords).Concat(dropdowns))
                if (!listed.Contains(input.Id)) multi.AddToDefaultCategory(input.Id);
        }

        internal void Warn(string? objectId, string message) => diagnostics.Add(new GraphDiagnostic(DiagnosticSeverity.Warning, objectId, message));

        internal void Fail(string? objectId, string message) => diagnostics.Add(new GraphDiagnostic(DiagnosticSeverity.Error, objectId, message));

        private MultiJsonLayout RequireMulti(string what) =>
            layout as MultiJsonLayout ?? throw new InvalidOperationException(
                $"Cannot {what} in {FilePath}: it is a legacy (Shader Graph 8 or older) graph; upgrade it to multi-JSON first.");

        private void RequireOwn(GraphNode node)
        {
            if (!ReferenceEquals(node.Document, this) || !nodes.Contains(node))
                throw new InvalidOperationException($"The node {node} is not in this document.");
        }

        /// <summary>Whether node <paramref name="to"/> is downstream of (or is) node <paramref name="from"/>.</summary>
        internal bool Reaches(string from, string to)
        {
            var seen = new HashSet<string>(StringComparer.Ordinal) { from };
            var pending = new Stack<string>();
            pending.Push(from);
            while (pending.Count > 0)
            {
                string current = pending.Pop();
                if (current == to) return true;
                foreach (var edge in edgeIndex.Leaving(current))
                    if (seen.Add(edge.Input.NodeId)) pending.Push(edge.Input.NodeId);
            }
            return false;
        }

        private string UniqueReferenceName(string displayName)
        {
            var taken = new HashSet<string>(StringComparer.Ordinal);
            foreach (var input in properties) taken.Add(input.ReferenceName);
            foreach (var input in keywords) taken.Add(input.ReferenceName);
            var builder = new StringBuilder("_");
            foreach (char c in displayName) builder.Append(char.IsLetterOrDigit(c) && c < 128 ? c : '_');
            string baseName = builder.ToString();
            string name = baseName;
            for (int i = 1; taken.Contains(name); i++) name = baseName + "_" + i;
            return name;
        }
    }
}
