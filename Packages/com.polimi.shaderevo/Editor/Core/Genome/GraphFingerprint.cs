#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Genome
{
    /// <summary>
    /// What a graph computes, as a hash: two graphs have the same fingerprint when the same nodes
    /// (types, settings, precision, unconnected values, numbers as written) feed the same blocks in
    /// the same way, reading the same properties and keywords (reference names included), under the
    /// same targets. Object ids, positions, display names, groups and preview states do not count,
    /// nor do nodes that feed no block and the values of connected inputs (the shader never reads
    /// them). Breeding compares offspring with their parents and the population by it; crossover
    /// compares subtrees by it.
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

        // Reference names count: a global property or a pipeline keyword is found by its name.
        private static readonly HashSet<string> InputNoise = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_ObjectId", "m_Guid", "m_Name", "m_UseCustomSlotLabel", "m_CustomSlotLabel", "m_DismissedVersion",
        };

        private static readonly HashSet<string> ObjectNoise = new HashSet<string>(StringComparer.Ordinal) { "m_ObjectId" };

        private readonly GraphDocument document;
        private readonly Dictionary<SlotReference, GraphEdge> into = new Dictionary<SlotReference, GraphEdge>();
        private readonly Dictionary<string, Hash128> nodeHashes = new Dictionary<string, Hash128>(StringComparer.Ordinal);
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
        public string Output(GraphSlot output)
        {
            var hash = new Hasher();
            hash.Add(NodeHash(output.Node));
            hash.Add(output.SlotId);
            return hash.Result.ToString();
        }

        /// <summary>The fingerprint of what input slot <paramref name="input"/> receives: its edge's source, or its own value.</summary>
        public string Input(GraphSlot input)
        {
            var hash = new Hasher();
            AddInput(ref hash, input);
            return hash.Result.ToString();
        }

        private void AddInput(ref Hasher hash, GraphSlot input)
        {
            if (into.TryGetValue(input.Reference, out var edge) && document.FindNode(edge.Output.NodeId) is GraphNode source)
            {
                hash.Add("<-");
                hash.Add(NodeHash(source));
                hash.Add(edge.Output.SlotId);
            }
            else Add(ref hash, input.Json, SlotNoise, 0);
        }

        private string ComputeGraph()
        {
            var hash = new Hasher();
            foreach (var block in GenomeView.OrderedBlocks(document))
            {
                hash.Add(block.Name);
                AddInput(ref hash, block.Slot);
            }
            if (document.Root.Json["m_GraphPrecision"] is JsonNode precision) Add(ref hash, precision, ObjectNoise, 0);
            foreach (var target in document.Targets) Add(ref hash, target.Json, ObjectNoise, 0);
            return hash.Result.ToString();
        }

        /// <summary>The hash of a node with everything upstream of it, computed sources first without recursion (graphs can be deep).</summary>
        private Hash128 NodeHash(GraphNode start)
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
                    nodeHashes[node.Id] = HashOwn(node);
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
            return nodeHashes.TryGetValue(start.Id, out var hash) ? hash : default;
        }

        /// <summary>A node's own content with its slots by id, and for each connected input the hash of its source (already computed).</summary>
        private Hash128 HashOwn(GraphNode node)
        {
            var hash = new Hasher();
            Add(ref hash, node.Json, NodeNoise, 0);
            var slots = new List<GraphSlot>(node.Slots);
            slots.Sort((a, b) => a.SlotId.CompareTo(b.SlotId));
            foreach (var slot in slots)
            {
                hash.Add(slot.SlotId);
                if (slot.Direction == SlotDirection.Input && into.TryGetValue(slot.Reference, out var feed))
                {
                    Add(ref hash, slot.Json, ConnectedSlotNoise, 0);
                    hash.Add(nodeHashes.TryGetValue(feed.Output.NodeId, out var source) ? source : default);
                    hash.Add(feed.Output.SlotId);
                }
                else Add(ref hash, slot.Json, SlotNoise, 0);
            }
            return hash.Result;
        }

        /// <summary>Adds a JSON value, leaving out <paramref name="noise"/> at its top level and following object references.</summary>
        private void Add(ref Hasher hash, JsonNode value, HashSet<string> noise, int depth)
        {
            switch (value)
            {
                case JsonObject obj when obj.Count == 1 && obj["m_Id"] is JsonString reference:
                    // A reference to another object: what that object is, not its id.
                    var target = depth < 8 ? document.FindObject(reference.Value) : null;
                    if (target == null || target is GraphNode || target is GraphSlot) hash.Add("ref");
                    else Add(ref hash, target.Json, target is ShaderInput ? InputNoise : ObjectNoise, depth + 1);
                    break;
                case JsonObject obj:
                    hash.Add('{');
                    foreach (var member in obj.Members)
                    {
                        if (noise.Contains(member.Key)) continue;
                        hash.Add(member.Key);
                        Add(ref hash, member.Value, ObjectNoise, depth + 1);
                    }
                    hash.Add('}');
                    break;
                case JsonArray array:
                    hash.Add('[');
                    foreach (var item in array.Items) Add(ref hash, item, ObjectNoise, depth + 1);
                    hash.Add(']');
                    break;
                case JsonString text:
                    hash.Add('"');
                    hash.Add(text.Value);
                    break;
                case JsonNumber number:
                    // As written: Unity and ShaderEvo print each float one way, so the same value has the same lexeme.
                    hash.Add('#');
                    hash.Add(number.Lexeme);
                    break;
                default:
                    hash.Add((int)value.Kind);
                    break;
            }
        }

        /// <summary>A 128-bit hash value, printed as 32 hex digits.</summary>
        private readonly struct Hash128
        {
            public Hash128(ulong high, ulong low)
            {
                High = high;
                Low = low;
            }

            public ulong High { get; }

            public ulong Low { get; }

            public override string ToString() => High.ToString("x16", CultureInfo.InvariantCulture) + Low.ToString("x16", CultureInfo.InvariantCulture);
        }

        /// <summary>
        /// Two independent 64-bit lanes (FNV-1a steps, finished with SplitMix64): fast, allocation-free
        /// and, at 128 bits, with no collision to expect among the graphs one session sees.
        /// </summary>
        private struct Hasher
        {
            private ulong a, b;
            private bool started;

            public void Add(char c)
            {
                Start();
                a = (a ^ c) * 0x100000001b3UL;
                b = (b ^ c) * 0x00000100000001b3UL ^ (b >> 29);
            }

            public void Add(string text)
            {
                foreach (char c in text) Add(c);
                Add('\0');
            }

            public void Add(long value)
            {
                for (int i = 0; i < 64; i += 16) Add((char)((value >> i) & 0xffff));
            }

            public void Add(int value) => Add((long)value);

            public void Add(Hash128 value)
            {
                Add((long)value.High);
                Add((long)value.Low);
            }

            public Hash128 Result
            {
                get
                {
                    Start();
                    return new Hash128(Mix(a), Mix(b ^ 0x9e3779b97f4a7c15UL));
                }
            }

            private void Start()
            {
                if (started) return;
                a = 0xcbf29ce484222325UL;
                b = 0x84222325cbf29ce4UL;
                started = true;
            }

            private static ulong Mix(ulong z)
            {
                z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9UL;
                z = (z ^ (z >> 27)) * 0x94d049bb133111ebUL;
                return z ^ (z >> 31);
            }
        }
    }
}
