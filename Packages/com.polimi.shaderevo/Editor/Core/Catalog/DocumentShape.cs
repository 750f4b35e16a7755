#nullable enable
using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>
    /// The object shapes one Unity version wrote into a file, learnt from the file itself: the base
    /// members of its stock nodes (every member up to <c>m_CustomColors</c>, in order, vendor members
    /// such as <c>m_NodeLOD</c> with the value the file's nodes carry) and, per slot class, the
    /// member sequence of its slots. A Unity version writes every node and slot of a file the same
    /// way, so a node made for another version (the catalog's Shader Graph 14 nodes, a copy from a
    /// parent written by another Unity) is conformed to the file's shapes when it joins it
    /// (<see cref="Conform"/>): members the file's version writes are added with the value the
    /// file's objects carry or Unity's default, members it never writes are removed, order is the file's.
    /// A slot class the file has no slot of takes the file's slot base and the catalog's (Shader Graph
    /// 14's) members for the class, with <c>m_LiteralMode</c> when the file's version writes it.
    /// </summary>
    public sealed class DocumentShape
    {
        private const string StockPrefix = "UnityEditor.";
        private const string LastBaseMember = "m_CustomColors";
        private const string LastSlotBaseMember = "m_StageCapability";
        private const string LiteralMode = "m_LiteralMode";

        // Learnt once per document: every node that joins is conformed, so the shape never changes.
        private static readonly ConditionalWeakTable<GraphDocument, DocumentShape> Learnt = new ConditionalWeakTable<GraphDocument, DocumentShape>();

        /// <summary>
        /// The slot classes that carry <c>m_LiteralMode</c> in the versions that write it (Shader Graph
        /// 17.3, Unity 6.3: the classes implementing <c>IMaterialSlotSupportsLiteralMode</c>); a file with
        /// one such slot gives new slots of these classes the member too, after the class's own members.
        /// </summary>
        private static readonly HashSet<string> LiteralModeClasses = new HashSet<string>(StringComparer.Ordinal)
        {
            "UnityEditor.ShaderGraph.Vector1MaterialSlot", "UnityEditor.ShaderGraph.DynamicVectorMaterialSlot",
        };

        /// <summary>
        /// Members every version writes, which carry meaning (an absent <c>m_SlotType</c> makes an input):
        /// an object and a shape that disagree on one of them mean a damaged file or object, and the
        /// object is left as it is rather than spreading the damage.
        /// </summary>
        private static readonly HashSet<string> Core = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_Type", "m_ObjectId", "m_Group", "m_Name", "m_DrawState", "m_Slots", "m_Precision", "m_PreviewExpanded", "m_CustomColors",
            "m_Id", "m_DisplayName", "m_SlotType", "m_Hidden", "m_ShaderOutputName", "m_StageCapability", "m_Value", "m_DefaultValue",
        };

        private readonly Shape? nodeBase;
        private readonly Dictionary<string, Shape> slotShapes = new Dictionary<string, Shape>(StringComparer.Ordinal);
        private readonly Shape? slotBase;
        private readonly bool literalMode;

        private DocumentShape(GraphDocument document, GraphNode? except)
        {
            var bases = new List<JsonObject>();
            var slots = new Dictionary<string, List<JsonObject>>(StringComparer.Ordinal);
            var allSlots = new List<JsonObject>();
            foreach (var node in document.Nodes)
            {
                if (ReferenceEquals(node, except)) continue;
                if (IsStock(node) && node.Json.IndexOf(LastBaseMember) >= 0) bases.Add(node.Json);
                foreach (var slot in node.Slots)
                {
                    if (!slots.TryGetValue(slot.TypeName, out var list)) slots[slot.TypeName] = list = new List<JsonObject>();
                    list.Add(slot.Json);
                    if (slot.Json.IndexOf(LastSlotBaseMember) >= 0) allSlots.Add(slot.Json);
                    literalMode |= slot.Json[LiteralMode] != null;
                }
            }
            nodeBase = Shape.MostCommon(bases, LastBaseMember);
            slotBase = Shape.MostCommon(allSlots, LastSlotBaseMember);
            foreach (var pair in slots) slotShapes[pair.Key] = Shape.MostCommon(pair.Value, null)!;
        }

        /// <summary>
        /// The shapes of <paramref name="document"/>, learnt from its nodes other than
        /// <paramref name="joining"/> (the node about to be conformed) the first time they are asked for.
        /// </summary>
        public static DocumentShape Of(GraphDocument document, GraphNode? joining = null)
        {
            if (document == null) throw new ArgumentNullException(nameof(document));
            return Learnt.GetValue(document, d => new DocumentShape(d, joining));
        }

        /// <summary>
        /// Gives <paramref name="copy"/>, a copy of <paramref name="original"/> about to be edited, the
        /// original's shapes: learnt before the edits remove nodes (the only slot of a class may go
        /// before a copied slot of that class comes in), and once for all the copies of one parent.
        /// </summary>
        public static void Share(GraphDocument original, GraphDocument copy)
        {
            var shape = Of(original);
            if (copy == null) throw new ArgumentNullException(nameof(copy));
            if (!Learnt.TryGetValue(copy, out _)) Learnt.Add(copy, shape);
        }

        /// <summary>
        /// Gives <paramref name="node"/> (a stock node) the file's base members and each of its slots the
        /// file's member sequence for its class; objects that already have them are left untouched, so
        /// their text is kept. A node of a vendor's own type keeps its members; its slots are conformed.
        /// </summary>
        public void Conform(GraphNode node)
        {
            if (node == null) throw new ArgumentNullException(nameof(node));
            if (nodeBase != null && IsStock(node) && node.Json.IndexOf(LastBaseMember) >= 0)
                Rearrange(node.Json, NodeMembers(node.Json, nodeBase));
            foreach (var slot in node.Slots)
            {
                var members = SlotMembers(slot);
                if (members != null) Rearrange(slot.Json, members);
            }
        }

        private static bool IsStock(GraphNode node) => node.TypeName.StartsWith(StockPrefix, StringComparison.Ordinal);

        /// <summary>The node's members: the file's base, then its own members (those after <c>m_CustomColors</c>).</summary>
        private static List<KeyValuePair<string, JsonNode>> NodeMembers(JsonObject json, Shape shape)
        {
            var result = new List<KeyValuePair<string, JsonNode>>();
            // A missing m_SGVersion reads as 0: a node of a later version keeps its own (or Unity would run the
            // type's upgrade on it, which changes what it computes), unless the file's version writes it as m_NodeVersion.
            if (json["m_SGVersion"] is JsonNumber version && version.Lexeme != "0" && !shape.Keys.Contains("m_SGVersion") && !shape.Keys.Contains("m_NodeVersion"))
                result.Add(new KeyValuePair<string, JsonNode>("m_SGVersion", version));
            foreach (var key in shape.Keys) result.Add(new KeyValuePair<string, JsonNode>(key, json[key] ?? shape.Fill(key, json)));
            bool own = false;
            foreach (var member in json.Members)
            {
                if (own) result.Add(member);
                own |= member.Key == LastBaseMember;
            }
            return result;
        }

        /// <summary>The slot's members in the file's sequence for its class; null when the file tells nothing about them.</summary>
        private List<KeyValuePair<string, JsonNode>>? SlotMembers(GraphSlot slot)
        {
            var json = slot.Json;
            var result = new List<KeyValuePair<string, JsonNode>>();
            if (slotShapes.TryGetValue(slot.TypeName, out var shape))
            {
                foreach (var key in shape.Keys) result.Add(new KeyValuePair<string, JsonNode>(key, json[key] ?? shape.Fill(key, json)));
                return result;
            }
            // A class the file has no slot of: the file's slot base, then the class's own members as the
            // catalog has them (as the copied slot has them for a class the catalog lacks), with literal
            // mode where the file's version writes it; values are the slot's own where it has them.
            if (slotBase == null || json.IndexOf(LastSlotBaseMember) < 0) return null;
            foreach (var key in slotBase.Keys) result.Add(new KeyValuePair<string, JsonNode>(key, json[key] ?? slotBase.Fill(key, json)));
            if (NodeCatalog.Default.SlotFields(slot.TypeName) is JsonObject fields)
                foreach (var field in fields.Members) result.Add(new KeyValuePair<string, JsonNode>(field.Key, json[field.Key] ?? field.Value.Clone()));
            else
            {
                bool own = false;
                foreach (var member in json.Members)
                {
                    if (own && member.Key != LiteralMode) result.Add(member);
                    own |= member.Key == LastSlotBaseMember;
                }
            }
            if (literalMode && LiteralModeClasses.Contains(slot.TypeName))
                result.Add(new KeyValuePair<string, JsonNode>(LiteralMode, json[LiteralMode] ?? Shape.Default(LiteralMode)));
            return result;
        }

        /// <summary>Rewrites <paramref name="json"/> to hold exactly <paramref name="members"/> in order, unless it already does.</summary>
        private static void Rearrange(JsonObject json, List<KeyValuePair<string, JsonNode>> members)
        {
            bool same = json.Count == members.Count;
            for (int i = 0; same && i < members.Count; i++) same = json.Members[i].Key == members[i].Key;
            if (same) return;
            var keys = new HashSet<string>(StringComparer.Ordinal);
            foreach (var member in members) keys.Add(member.Key);
            foreach (var key in Core)
                if (keys.Contains(key) != (json.IndexOf(key) >= 0)) return;
            // Removing detaches the values the object keeps, so they can be set again in the new order.
            while (json.Count > 0) json.Remove(json.Members[json.Count - 1].Key);
            foreach (var member in members) json.Set(member.Key, member.Value);
        }

        /// <summary>A member sequence the file's objects share, with the values they carry found when needed.</summary>
        private sealed class Shape
        {
            private readonly List<JsonObject> sources;
            private readonly Dictionary<string, JsonNode?> values = new Dictionary<string, JsonNode?>(StringComparer.Ordinal);

            private Shape(List<string> keys, List<JsonObject> sources)
            {
                Keys = keys;
                this.sources = sources;
            }

            /// <summary>The members in order.</summary>
            public List<string> Keys { get; }

            /// <summary>
            /// The sequence most of <paramref name="objects"/> have (up to <paramref name="last"/>, or
            /// whole), the first such in file order on a tie; null for no objects.
            /// </summary>
            public static Shape? MostCommon(List<JsonObject> objects, string? last)
            {
                if (objects.Count == 0) return null;
                var groups = new Dictionary<string, (List<string> Keys, List<JsonObject> Sources)>(StringComparer.Ordinal);
                string? best = null;
                foreach (var json in objects)
                {
                    var keys = new List<string>();
                    foreach (var member in json.Members)
                    {
                        keys.Add(member.Key);
                        if (member.Key == last) break;
                    }
                    string id = string.Join("\n", keys);
                    if (!groups.TryGetValue(id, out var group)) groups[id] = group = (keys, new List<JsonObject>());
                    group.Sources.Add(json);
                    if (best == null || group.Sources.Count > groups[best].Sources.Count) best = id;
                }
                return new Shape(groups[best!].Keys, groups[best!].Sources);
            }

            /// <summary>A member <paramref name="json"/> lacks: the value most of the file's objects carry, else Unity's default.</summary>
            public JsonNode Fill(string key, JsonObject json)
            {
                // Before m_SGVersion existed, a node's version was m_NodeVersion: a version is the node's own, not the file's.
                if (key == "m_NodeVersion" || key == "m_SGVersion")
                    return json[key == "m_NodeVersion" ? "m_SGVersion" : "m_NodeVersion"]?.Clone() ?? JsonNumber.FromInteger(0);
                if (!values.TryGetValue(key, out var value))
                {
                    var counts = new Dictionary<string, int>(StringComparer.Ordinal);
                    int top = 0;
                    foreach (var source in sources)
                    {
                        if (!(source[key] is JsonNode candidate)) continue;
                        string text = candidate.ToString();
                        int count = counts[text] = counts.TryGetValue(text, out int n) ? n + 1 : 1;
                        if (count > top)
                        {
                            top = count;
                            value = candidate;
                        }
                    }
                    values[key] = value;
                }
                return value?.Clone() ?? Default(key);
            }

            /// <summary>What Unity writes for <paramref name="key"/> on a new object.</summary>
            public static JsonNode Default(string key)
            {
                switch (key)
                {
                    case "m_Group": return MultiJsonObjects.Reference("");
                    case "synonyms":
                    case "m_Labels":
                        return new JsonArray();
                    case "m_PreviewExpanded": return JsonLiteral.FromBoolean(true);
                    case "m_CustomColors": return new JsonObject().Set("m_SerializableColors", new JsonArray());
                    case LiteralMode:
                    case "m_Hidden":
                    case "m_BareResource":
                        return JsonLiteral.FromBoolean(false);
                    default: return JsonNumber.FromInteger(0);
                }
            }
        }
    }
}
