#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Genome
{
    /// <summary>
    /// The genome of a graph: the forest of subtrees that feed the output blocks of the master stack,
    /// with the topology queries the evolutionary operators need. A view, computed from the document's
    /// edges when created; make a new one after editing the graph.
    /// </summary>
    public sealed class GenomeView
    {
        private readonly GraphDocument document;
        private readonly Dictionary<string, List<GraphEdge>> into = new Dictionary<string, List<GraphEdge>>(StringComparer.Ordinal);
        private readonly Dictionary<string, List<GraphEdge>> from = new Dictionary<string, List<GraphEdge>>(StringComparer.Ordinal);
        private readonly Dictionary<OutputBlock, IReadOnlyList<GraphNode>> subtrees = new Dictionary<OutputBlock, IReadOnlyList<GraphNode>>();
        private readonly Dictionary<OutputBlock, HashSet<GraphNode>> members = new Dictionary<OutputBlock, HashSet<GraphNode>>();

        /// <summary>The graph this is a view of.</summary>
        public GraphDocument Document => document;

        /// <summary>The genome of <paramref name="document"/> (a multi-JSON graph: upgrade legacy graphs first).</summary>
        public GenomeView(GraphDocument document)
        {
            this.document = document ?? throw new ArgumentNullException(nameof(document));
            Blocks = OrderedBlocks(document);
            foreach (var edge in document.Edges)
            {
                Add(into, edge.Input.NodeId, edge);
                Add(from, edge.Output.NodeId, edge);
            }
            foreach (var block in Blocks)
            {
                var subtree = Collect(block.Node.Id, upstream: true, includeStart: false);
                subtrees[block] = subtree;
                members[block] = new HashSet<GraphNode>(subtree);
            }
        }

        /// <summary>The output blocks, vertex first, in the order of the master stack.</summary>
        public IReadOnlyList<OutputBlock> Blocks { get; }

        /// <summary>
        /// <paramref name="document"/>'s <see cref="Blocks"/>, without the subtrees a view finds: for a
        /// caller that needs only these (a graph's fingerprint).
        /// </summary>
        /// <exception cref="ArgumentException">The document is a legacy graph.</exception>
        internal static List<OutputBlock> OrderedBlocks(GraphDocument document)
        {
            if (document.Format != DocumentFormat.MultiJson)
                throw new ArgumentException($"{document.FilePath} is a legacy graph; upgrade it before evolving it.", nameof(document));
            return document.OutputBlocks.OrderBy(b => BlockOrder.IndexOf(b.Name) is int i && i >= 0 ? i : BlockOrder.Count).ToList();
        }

        /// <summary>The block named <paramref name="descriptor"/> (<c>SurfaceDescription.BaseColor</c>), or null.</summary>
        public OutputBlock? Block(string descriptor) => Blocks.FirstOrDefault(b => b.Name == descriptor);

        /// <summary>The nodes of the subtree feeding <paramref name="block"/>, each before the nodes it feeds (sources first).</summary>
        public IReadOnlyList<GraphNode> Subtree(OutputBlock block) => subtrees.TryGetValue(block, out var nodes) ? nodes : Array.Empty<GraphNode>();

        /// <summary>The nodes <paramref name="node"/> depends on, directly or not (not itself), sources first.</summary>
        public IReadOnlyList<GraphNode> Upstream(GraphNode node) => Collect(node.Id, upstream: true, includeStart: false);

        /// <summary>The nodes that depend on <paramref name="node"/>, directly or not (not itself), blocks included.</summary>
        public IReadOnlyList<GraphNode> Downstream(GraphNode node) => Collect(node.Id, upstream: false, includeStart: false);

        /// <summary>The blocks whose subtree contains <paramref name="node"/>.</summary>
        public IReadOnlyList<OutputBlock> BlocksFedBy(GraphNode node) => Blocks.Where(b => members[b].Contains(node)).ToList();

        /// <summary>Nodes that feed more than one block (crossover must copy them for each subtree it moves).</summary>
        public IReadOnlyList<GraphNode> SharedNodes =>
            document.Nodes.Where(n => n.Kind != NodeKind.Block && Blocks.Count(b => members[b].Contains(n)) > 1).ToList();

        /// <summary>
        /// The stages a node's value is used in: vertex, fragment or both, from the blocks it feeds;
        /// <see cref="StageCapability.None"/> for a node that feeds no block.
        /// </summary>
        public StageCapability EffectiveStage(GraphNode node)
        {
            var stage = StageCapability.None;
            foreach (var block in BlocksFedBy(node))
                stage |= block.Stage == ShaderStage.Vertex ? StageCapability.Vertex : StageCapability.Fragment;
            return stage;
        }

        /// <summary>The input slots of a subtree's nodes (and of the block) that no edge feeds: the leaves a mutation may grow from or perturb.</summary>
        public IReadOnlyList<GraphSlot> OpenInputs(OutputBlock block)
        {
            var result = new List<GraphSlot>();
            foreach (var node in Subtree(block).Concat(new[] { block.Node }))
                foreach (var slot in node.Slots)
                    if (slot.Direction == SlotDirection.Input && !slot.Hidden && !IsFed(slot)) result.Add(slot);
            return result;
        }

        /// <summary>
        /// The constants of the subtree feeding <paramref name="block"/> (and of the block itself) with
        /// their ranges: colors in [0, 1] (HDR [0, 4]), the [0, 1] blocks (Smoothness, Metallic,
        /// Occlusion, Alpha, Alpha Clip) in [0, 1], slider properties in their slider range, the rest
        /// relative to their value. Inputs bound to mesh data when unconnected (UV, position, ...) are not leaves.
        /// </summary>
        public IReadOnlyList<Leaf> Leaves(OutputBlock block)
        {
            var leaves = new List<Leaf>();
            if (!IsFed(block.Slot) && !IsBound(block.Slot))
                AddSlot(leaves, block.Node, block.Slot, $"block {block.Name}", UnitBlocks.Contains(block.Name));
            foreach (var node in Subtree(block))
            {
                foreach (var slot in node.Slots)
                    if (slot.Direction == SlotDirection.Input && !slot.Hidden && !IsFed(slot) && !IsBound(slot))
                        AddSlot(leaves, node, slot, $"{node.ShortTypeName} {node.Id} {slot.DisplayName}", false);
                if (node.ShortTypeName == "ColorNode" && node.GetSetting("m_Color") is JsonObject color && IsConstant(color["color"]))
                    leaves.Add(new Leaf(node, color, "color", $"Color {node.Id}", 0, (color["mode"] as JsonNumber)?.Lexeme == "1" ? 4 : 1, false));
                if (node.Kind == NodeKind.Property && document.FindInput(node.PropertyId ?? "") is ShaderInput property)
                {
                    string what = $"property {property.DisplayName}";
                    if (property.Value is JsonNumber && (property.Json["m_FloatType"] as JsonNumber)?.Lexeme == "1" && property.Json["m_RangeValues"] is JsonObject range
                        && range["x"] is JsonNumber low && range["y"] is JsonNumber high)
                        leaves.Add(new Leaf(node, property.Json, "m_Value", what, low.ToSingle(), high.ToSingle(), false));
                    else if (property.Value is JsonNumber)
                        leaves.Add(new Leaf(node, property.Json, "m_Value", what, 0, 0, true));
                    else if (property.ShortTypeName == "ColorShaderProperty" && IsConstant(property.Value))
                        leaves.Add(new Leaf(node, property.Json, "m_Value", what, 0, (property.Json["m_ColorMode"] as JsonNumber)?.Lexeme == "1" ? 4 : 1, false));
                }
            }
            return leaves;
        }

        /// <summary>A number, or a vector or color of up to four numbers: a value a mutation can move (files may hold anything).</summary>
        private static bool IsConstant(JsonNode? value) =>
            value is JsonNumber || (value is JsonObject obj && obj.Count > 0 && obj.Count <= 4 && obj.Members.All(m => m.Value is JsonNumber));

        /// <summary>Whether <paramref name="slot"/>'s class reads mesh data when unconnected, so its value is unused.</summary>
        public static bool IsBound(GraphSlot slot) => Array.IndexOf(BoundSlots, slot.ShortTypeName) >= 0;

        private static void AddSlot(List<Leaf> leaves, GraphNode node, GraphSlot slot, string what, bool unit)
        {
            if (!IsConstant(slot.Value)) return;
            bool color = slot.ShortTypeName.StartsWith("ColorRGB", StringComparison.Ordinal);
            bool hdr = color && (slot.Json["m_ColorMode"] as JsonNumber)?.Lexeme == "1";
            leaves.Add(unit || color ? new Leaf(node, slot.Json, "m_Value", what, 0, hdr ? 4 : 1, false) : new Leaf(node, slot.Json, "m_Value", what, 0, 0, true));
        }

        private static readonly string[] BoundSlots =
        {
            "UVMaterialSlot", "PositionMaterialSlot", "NormalMaterialSlot", "TangentMaterialSlot", "BitangentMaterialSlot",
            "ViewDirectionMaterialSlot", "ScreenPositionMaterialSlot", "VertexColorMaterialSlot",
        };

        private static readonly HashSet<string> UnitBlocks = new HashSet<string>(StringComparer.Ordinal)
        {
            "SurfaceDescription.Smoothness", "SurfaceDescription.Metallic", "SurfaceDescription.Occlusion",
            "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };

        /// <summary>Whether an edge feeds <paramref name="input"/>.</summary>
        public bool IsFed(GraphSlot input) =>
            into.TryGetValue(input.Node.Id, out var edges) && edges.Exists(e => e.Input.SlotId == input.SlotId);

        private List<GraphNode> Collect(string start, bool upstream, bool includeStart)
        {
            // Depth-first, emitting a node after everything on its far side: sources first going up.
            var order = new List<GraphNode>();
            var seen = new HashSet<string>(StringComparer.Ordinal);
            var stack = new Stack<(string Id, bool Expanded)>();
            stack.Push((start, false));
            while (stack.Count > 0)
            {
                var (id, expanded) = stack.Pop();
                if (expanded)
                {
                    if ((includeStart || id != start) && document.FindNode(id) is GraphNode node) order.Add(node);
                    continue;
                }
                if (!seen.Add(id)) continue;
                stack.Push((id, true));
                var edges = (upstream ? into : from).TryGetValue(id, out var list) ? list : new List<GraphEdge>();
                for (int i = edges.Count - 1; i >= 0; i--)
                {
                    string next = upstream ? edges[i].Output.NodeId : edges[i].Input.NodeId;
                    if (!seen.Contains(next)) stack.Push((next, false));
                }
            }
            if (!upstream) order.Reverse();
            return order;
        }

        private static void Add(Dictionary<string, List<GraphEdge>> index, string key, GraphEdge edge)
        {
            if (!index.TryGetValue(key, out var list)) index[key] = list = new List<GraphEdge>();
            list.Add(edge);
        }

        private static readonly List<string> BlockOrder = new List<string>
        {
            "VertexDescription.Position", "VertexDescription.Normal", "VertexDescription.Tangent",
            "SurfaceDescription.BaseColor", "SurfaceDescription.NormalTS", "SurfaceDescription.NormalOS", "SurfaceDescription.NormalWS",
            "SurfaceDescription.Metallic", "SurfaceDescription.Specular", "SurfaceDescription.Smoothness", "SurfaceDescription.Emission",
            "SurfaceDescription.Occlusion", "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };
    }
}
