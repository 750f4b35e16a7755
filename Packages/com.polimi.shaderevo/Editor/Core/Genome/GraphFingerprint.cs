#nullable enable
using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Globalization;
using System.Runtime.CompilerServices;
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

        /// <summary>
        /// The hashes of objects as they were read, by the text they came from: a copy keeps the text of
        /// every object its edits do not touch, so offspring re-hash only what their operators changed.
        /// Keyed by offset and the members left out (<see cref="Part"/>).
        /// </summary>
        private static readonly ConditionalWeakTable<JsonSource, ConcurrentDictionary<long, Hash128>> ReadObjects =
            new ConditionalWeakTable<JsonSource, ConcurrentDictionary<long, Hash128>>();

        /// <summary>Which members of an object are left out of its hash.</summary>
        private enum Part { Node, Slot, ConnectedSlot, Other }

        private readonly GraphDocument document;
        private readonly Dictionary<SlotReference, GraphEdge> into;
        private readonly Dictionary<string, Hash128> nodeHashes;
        private readonly Stack<(GraphNode Node, bool Ready)> pending = new Stack<(GraphNode, bool)>();
        private readonly HashSet<string> entered = new HashSet<string>(StringComparer.Ordinal);
        private string? graph;
        // References looked up while hashing: a hash that looked one up depends on another object, so it is not kept.
        private int lookups;

        /// <summary>The fingerprints of <paramref name="document"/> (a view: make a new one after editing it).</summary>
        public GraphFingerprint(GraphDocument document)
        {
            this.document = document ?? throw new ArgumentNullException(nameof(document));
            into = new Dictionary<SlotReference, GraphEdge>(document.Edges.Count);
            nodeHashes = new Dictionary<string, Hash128>(document.Nodes.Count, StringComparer.Ordinal);
            foreach (var edge in document.Edges) into[edge.Input] = edge;
        }

        /// <summary>The graph fingerprinted.</summary>
        internal GraphDocument Document => document;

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
            else hash.Add(ObjectHash(input.Json, Part.Slot));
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
            foreach (var target in document.Targets) hash.Add(ObjectHash(target.Json, Part.Other));
            return hash.Result.ToString();
        }

        /// <summary>The hash of a node with everything upstream of it, computed sources first without recursion (graphs can be deep).</summary>
        private Hash128 NodeHash(GraphNode start)
        {
            if (nodeHashes.TryGetValue(start.Id, out var known)) return known;
            pending.Clear();
            entered.Clear();
            pending.Push((start, false));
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
            hash.Add(ObjectHash(node.Json, Part.Node));
            var slots = BySlotId(node.Slots);
            for (int i = 0; i < slots.Count; i++)
            {
                var slot = slots[i];
                hash.Add(slot.SlotId);
                if (slot.Direction == SlotDirection.Input && into.TryGetValue(slot.Reference, out var feed))
                {
                    hash.Add(ObjectHash(slot.Json, Part.ConnectedSlot));
                    hash.Add(nodeHashes.TryGetValue(feed.Output.NodeId, out var source) ? source : default);
                    hash.Add(feed.Output.SlotId);
                }
                else hash.Add(ObjectHash(slot.Json, Part.Slot));
            }
            return hash.Result;
        }

        /// <summary>The slots in the order of their ids: as they are when they already are (nearly always), else sorted.</summary>
        private static IReadOnlyList<GraphSlot> BySlotId(IReadOnlyList<GraphSlot> slots)
        {
            for (int i = 1; i < slots.Count; i++)
                if (slots[i - 1].SlotId > slots[i].SlotId)
                {
                    var sorted = new List<GraphSlot>(slots);
                    sorted.Sort((a, b) => a.SlotId.CompareTo(b.SlotId));
                    return sorted;
                }
            return slots;
        }

        /// <summary>The hash of one object's JSON without the members <paramref name="part"/> leaves out, from <see cref="ReadObjects"/> when it is as read.</summary>
        private Hash128 ObjectHash(JsonNode json, Part part)
        {
            ConcurrentDictionary<long, Hash128>? known = null;
            long key = 0;
            if (!json.IsChanged && json.Source is JsonSource source)
            {
                known = ReadObjects.GetValue(source, _ => new ConcurrentDictionary<long, Hash128>());
                key = ((long)json.SourceOffset << 2) | (long)part;
                if (known.TryGetValue(key, out var cached)) return cached;
            }
            var hash = new Hasher();
            int before = lookups;
            Add(ref hash, json, part switch { Part.Node => NodeNoise, Part.Slot => SlotNoise, Part.ConnectedSlot => ConnectedSlotNoise, _ => ObjectNoise }, 0);
            var result = hash.Result;
            if (known != null && lookups == before) known[key] = result;
            return result;
        }

        /// <summary>Adds a JSON value, leaving out <paramref name="noise"/> at its top level and following object references.</summary>
        private void Add(ref Hasher hash, JsonNode value, HashSet<string> noise, int depth)
        {
            switch (value)
            {
                case JsonObject obj when obj.Count == 1 && obj["m_Id"] is JsonString reference:
                    // A reference to another object: what that object is, not its id.
                    if (depth < 8) lookups++;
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
