#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Security.Cryptography;
using System.Text;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Genome
{
    /// <summary>
    /// What a graph computes, as a hash: two graphs have the same fingerprint when the same nodes
    /// (types, settings, precision, unconnected values) feed the same blocks in the same way, reading
    /// the same properties and keywords, under the same targets. Object ids, positions, display and
    /// reference names, groups and preview states do not count, nor do nodes that feed no block and
    /// the values of connected inputs (the shader never reads them). Breeding compares offspring with
    /// their parents and the population by it; crossover compares subtrees by it.
    /// </summary>
    public sealed class GraphFingerprint
    {
        private static readonly HashSet<string> NodeNoise = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_ObjectId", "m_Group", "m_Name", "m_DrawState", "m_PreviewExpanded", "m_PreviewMode", "m_DismissedVersion",
            "m_CustomColors", "synonyms", "m_Slots",
        };

        private static readonly HashSet<string> SlotNoise = new HashSet<string>(StringComparer.Ordinal) { "m_ObjectId", "m_DisplayName" };

        private static readonly HashSet<string> ConnectedSlotNoise = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_ObjectId", "m_DisplayName", "m_Value", "m_DefaultValue",
        };

        private static readonly HashSet<string> InputNoise = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_ObjectId", "m_Guid", "m_Name", "m_DefaultReferenceName", "m_OverrideReferenceName", "m_RefNameGeneratedByDisplayName",
            "m_DefaultRefNameVersion", "m_UseCustomSlotLabel", "m_CustomSlotLabel", "m_DismissedVersion",
        };

        private static readonly HashSet<string> ObjectNoise = new HashSet<string>(StringComparer.Ordinal) { "m_ObjectId" };

        private readonly GraphDocument document;
        private readonly Dictionary<SlotReference, GraphEdge> into = new Dictionary<SlotReference, GraphEdge>();
        private readonly Dictionary<string, string> nodeHashes = new Dictionary<string, string>(StringComparer.Ordinal);
        private string? graph;

        /// <summary>The fingerprints of <paramref name="document"/> (a view: make a new one after editing it).</summary>
        public GraphFingerprint(GraphDocument document)
        {
            this.document = document ?? throw new ArgumentNullException(nameof(document));
            foreach (var edge in document.Edges) into[edge.Input] = edge;
        }

        /// <summary>The fingerprint of the whole graph: its blocks, what feeds them, and its targets.</summary>
        public string Graph => graph ??= ComputeGraph();

        /// <summary>The fingerprint of <paramref name="document"/>.</summary>
        public static string Of(GraphDocument document) => new GraphFingerprint(document).Graph;

        /// <summary>The fingerprint of what output slot <paramref name="output"/> carries: its node and everything upstream.</summary>
        public string Output(GraphSlot output) => NodeHash(output.Node) + ":" + output.SlotId.ToString(CultureInfo.InvariantCulture);

        /// <summary>The fingerprint of what input slot <paramref name="input"/> receives: its edge's source, or its own value.</summary>
        public string Input(GraphSlot input)
        {
            if (into.TryGetValue(input.Reference, out var edge) && document.FindSlot(edge.Output) is GraphSlot source) return "<-" + Output(source);
            var text = new StringBuilder();
            Write(text, input.Json, SlotNoise, 0);
            return text.ToString();
        }

        private string ComputeGraph()
        {
            var text = new StringBuilder();
            foreach (var block in new GenomeView(document).Blocks) text.Append(block.Name).Append('=').Append(Input(block.Slot)).Append('\n');
            if (document.Root.Json["m_GraphPrecision"] is JsonNode precision) Write(text.Append("precision "), precision, ObjectNoise, 0);
            foreach (var target in document.Targets) Write(text.Append("\ntarget "), target.Json, ObjectNoise, 0);
            return Hash(text.ToString());
        }

        /// <summary>The hash of a node with everything upstream of it, computed sources first without recursion (graphs can be deep).</summary>
        private string NodeHash(GraphNode start)
        {
            if (nodeHashes.TryGetValue(start.Id, out var known)) return known;
            var pending = new Stack<(GraphNode Node, bool Ready)>();
            pending.Push((start, false));
            var entered = new HashSet<string>(StringComparer.Ordinal);
            while (pending.Count > 0)
            {
                var (node, ready) = pending.Pop();
                if (nodeHashes.ContainsKey(node.Id)) continue;
                if (ready)
                {
                    nodeHashes[node.Id] = Hash(NodeText(node));
                    continue;
                }
                // A cycle (only in invalid graphs) is cut where it closes, so this always ends.
                if (!entered.Add(node.Id)) continue;
                pending.Push((node, true));
                foreach (var slot in node.Slots)
                    if (slot.Direction == SlotDirection.Input && into.TryGetValue(slot.Reference, out var edge)
                        && document.FindNode(edge.Output.NodeId) is GraphNode source && !nodeHashes.ContainsKey(source.Id) && !entered.Contains(source.Id))
                        pending.Push((source, false));
            }
            return nodeHashes.TryGetValue(start.Id, out var hash) ? hash : "cycle";
        }

        private string NodeText(GraphNode node)
        {
            var text = new StringBuilder();
            Write(text, node.Json, NodeNoise, 0);
            var slots = new List<GraphSlot>(node.Slots);
            slots.Sort((a, b) => a.SlotId.CompareTo(b.SlotId));
            GraphEdge? feed = null;
            foreach (var slot in slots)
            {
                text.Append("\nslot ").Append(slot.SlotId.ToString(CultureInfo.InvariantCulture)).Append(' ');
                bool connected = slot.Direction == SlotDirection.Input && into.TryGetValue(slot.Reference, out feed);
                Write(text, slot.Json, connected ? ConnectedSlotNoise : SlotNoise, 0);
                if (connected)
                    text.Append(" <- ").Append(nodeHashes.TryGetValue(feed!.Output.NodeId, out var source) ? source : "cycle")
                        .Append(':').Append(feed.Output.SlotId.ToString(CultureInfo.InvariantCulture));
            }
            return text.ToString();
        }

        /// <summary>Canonical text of a JSON value, leaving out <paramref name="noise"/> at its top level and following object references.</summary>
        private void Write(StringBuilder text, JsonNode value, HashSet<string> noise, int depth)
        {
            switch (value)
            {
                case JsonObject obj when obj.Count == 1 && obj["m_Id"] is JsonString reference:
                    // A reference to another object: what that object is, not its id.
                    var target = depth < 8 ? document.FindObject(reference.Value) : null;
                    if (target == null || target is GraphNode || target is GraphSlot) text.Append("ref");
                    else Write(text, target.Json, target is ShaderInput ? InputNoise : ObjectNoise, depth + 1);
                    break;
                case JsonObject obj:
                    text.Append('{');
                    foreach (var member in obj.Members)
                    {
                        if (noise.Contains(member.Key)) continue;
                        text.Append(member.Key).Append(':');
                        Write(text, member.Value, ObjectNoise, depth + 1);
                        text.Append(',');
                    }
                    text.Append('}');
                    break;
                case JsonArray array:
                    text.Append('[');
                    foreach (var item in array.Items)
                    {
                        Write(text, item, ObjectNoise, depth + 1);
                        text.Append(',');
                    }
                    text.Append(']');
                    break;
                case JsonString str:
                    text.Append('"').Append(str.Value.Replace("\\", "\\\\").Replace("\"", "\\\"")).Append('"');
                    break;
                case JsonNumber number:
                    // By value: 0.5 and 0.50 are the same constant.
                    text.Append(number.ToDouble().ToString("R", CultureInfo.InvariantCulture));
                    break;
                default:
                    text.Append(value.Kind.ToString());
                    break;
            }
        }

        [ThreadStatic] private static SHA256? sha;

        private static string Hash(string text)
        {
            sha ??= SHA256.Create();
            byte[] digest = sha.ComputeHash(Encoding.UTF8.GetBytes(text));
            var hex = new StringBuilder(32);
            for (int i = 0; i < 16; i++) hex.Append(digest[i].ToString("x2", CultureInfo.InvariantCulture));
            return hex.ToString();
        }
    }
}
