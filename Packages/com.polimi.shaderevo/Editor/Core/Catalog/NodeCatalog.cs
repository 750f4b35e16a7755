#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>
    /// The stock node types ShaderEvo knows, loaded from data (<c>Catalog/nodes.json</c>): adding a
    /// node type is adding an entry. Each entry is checked against real files by the tests.
    /// </summary>
    public sealed class NodeCatalog
    {
        private const string ResourceName = "Polimi.ShaderEvo.Core.Catalog.nodes.json";
        private static readonly Lazy<NodeCatalog> Embedded = new Lazy<NodeCatalog>(LoadEmbedded);
        private readonly Dictionary<string, NodeDefinition> byType = new Dictionary<string, NodeDefinition>(StringComparer.Ordinal);
        private readonly List<NodeDefinition> nodes = new List<NodeDefinition>();
        private Dictionary<string, JsonObject>? slotFields;
        private readonly List<KeyValuePair<string, JsonObject>> otherSlots = new List<KeyValuePair<string, JsonObject>>();
        private readonly Dictionary<string, JsonObject> inputs = new Dictionary<string, JsonObject>(StringComparer.Ordinal);
        private readonly Dictionary<string, NodeDefinition> others = new Dictionary<string, NodeDefinition>(StringComparer.Ordinal);

        private NodeCatalog(string shaderGraphVersion) => ShaderGraphVersion = shaderGraphVersion;

        /// <summary>
        /// The catalog shipped with the package: an embedded resource in the .NET build, the package's
        /// <c>nodes.json</c> inside Unity.
        /// </summary>
        public static NodeCatalog Default => Embedded.Value;

        /// <summary>A catalog without entries, for checks that need no node knowledge.</summary>
        internal static readonly NodeCatalog Empty = new NodeCatalog("");

        /// <summary>The Shader Graph version the entries describe.</summary>
        public string ShaderGraphVersion { get; }

        /// <summary>Every node type, in catalog order.</summary>
        public IReadOnlyList<NodeDefinition> Nodes => nodes;

        /// <summary>The definition of <paramref name="typeName"/> (full C# name), or null for a type not in the catalog.</summary>
        public NodeDefinition? Find(string typeName) => byType.TryGetValue(typeName, out var found) ? found : null;

        /// <summary>
        /// The shape Shader Graph 14 writes a node of <paramref name="typeName"/> in: a catalog node's
        /// definition, or for a stock node that is not offered for creation (<c>"otherNodes"</c>: block,
        /// property, keyword, sub-graph, sub-graph output, custom function and redirect nodes, whose
        /// slots come from what they refer to) its version, synonyms and fields without slots. Null for other types.
        /// </summary>
        public NodeDefinition? FindShape(string typeName) => Find(typeName) ?? (others.TryGetValue(typeName, out var other) ? other : null);

        /// <summary>
        /// The own members (after <c>m_StageCapability</c>) of a fresh slot of class <paramref name="slotTypeName"/>,
        /// with its values, as the first catalog node with such a slot has them (<c>"otherSlots"</c> lists the
        /// classes only other nodes use); null for a class the catalog does not know.
        /// </summary>
        public JsonObject? SlotFields(string slotTypeName)
        {
            if (slotFields == null)
            {
                var fields = new Dictionary<string, JsonObject>(StringComparer.Ordinal);
                foreach (var definition in nodes)
                    foreach (var slot in definition.Slots)
                        if (!fields.ContainsKey(slot.TypeName)) fields[slot.TypeName] = slot.Fields;
                foreach (var other in otherSlots)
                    if (!fields.ContainsKey(other.Key)) fields[other.Key] = other.Value;
                slotFields = fields;
            }
            return slotFields.TryGetValue(slotTypeName, out var found) ? found : null;
        }

        /// <summary>
        /// The members (after <see cref="ShaderInput.BaseMembers"/>) Shader Graph 14 writes for a blackboard
        /// input of <paramref name="typeName"/> (a property type, or the keyword), in order, with a new
        /// one's values (<c>"inputs"</c>); null for a type the catalog does not know.
        /// </summary>
        public JsonObject? InputFields(string typeName) => inputs.TryGetValue(typeName, out var found) ? found : null;

        /// <summary>Reads a catalog file.</summary>
        public static NodeCatalog Load(string path) => Parse(File.ReadAllText(path), path);

        /// <summary>Reads catalog JSON; <paramref name="origin"/> names it in errors.</summary>
        public static NodeCatalog Parse(string json, string origin)
        {
            var source = new JsonSource(json, origin);
            var root = JsonParser.ParseValue(source, 0, json.Length, "the node catalog") as JsonObject
                       ?? throw new ShaderGraphFormatException(origin, "expected the catalog to be a JSON object", 1, 1);
            var catalog = new NodeCatalog(JsonRead.String(root, "shaderGraphVersion", null) ?? "");
            var list = JsonRead.Array(root, "nodes", null) ?? throw root.Error("expected the catalog to have a \"nodes\" array");
            foreach (var item in list.Items)
            {
                var entry = item as JsonObject ?? throw item.Error("expected a catalog entry to be an object");
                var node = ReadNode(entry);
                if (catalog.byType.ContainsKey(node.TypeName)) throw entry.Error($"expected each type once, found {node.TypeName} again");
                catalog.byType[node.TypeName] = node;
                catalog.nodes.Add(node);
            }
            foreach (var item in JsonRead.Array(root, "otherNodes", null)?.Items ?? Array.Empty<JsonNode>())
            {
                var entry = item as JsonObject ?? throw item.Error("expected an \"otherNodes\" entry to be an object");
                var node = ReadNode(entry);
                if (catalog.byType.ContainsKey(node.TypeName) || catalog.others.ContainsKey(node.TypeName))
                    throw entry.Error($"expected each type once, found {node.TypeName} again");
                catalog.others[node.TypeName] = node;
            }
            foreach (var item in JsonRead.Array(root, "inputs", null)?.Items ?? Array.Empty<JsonNode>())
            {
                var entry = item as JsonObject ?? throw item.Error("expected an \"inputs\" entry to be an object");
                string type = Required(entry, "type");
                if (catalog.inputs.ContainsKey(type)) throw entry.Error($"expected each input type once, found {type} again");
                catalog.inputs[type] = JsonRead.Object(entry, "fields", type) ?? throw entry.Error($"expected the input type {type} to list its \"fields\"");
            }
            foreach (var item in JsonRead.Array(root, "otherSlots", null)?.Items ?? Array.Empty<JsonNode>())
            {
                var entry = item as JsonObject ?? throw item.Error("expected an \"otherSlots\" entry to be an object");
                string type = Required(entry, "type");
                catalog.otherSlots.Add(new KeyValuePair<string, JsonObject>(type,
                    JsonRead.Object(entry, "fields", type) ?? throw entry.Error($"expected the slot class {type} to list its \"fields\"")));
            }
            return catalog;
        }

        private static NodeDefinition ReadNode(JsonObject entry)
        {
            string type = Required(entry, "type");
            var slots = ReadSlots(JsonRead.Array(entry, "slots", type), type);
            var variants = new List<SlotVariant>();
            foreach (var item in JsonRead.Array(entry, "slotVariants", type)?.Items ?? Array.Empty<JsonNode>())
            {
                var variant = item as JsonObject ?? throw item.Error($"expected the slot variants of {type} to be objects");
                var when = JsonRead.Object(variant, "when", type) ?? throw variant.Error($"expected a slot variant of {type} to say \"when\" it applies");
                variants.Add(new SlotVariant(new List<KeyValuePair<string, JsonNode>>(when.Members), ReadSlots(JsonRead.Array(variant, "slots", type), type)));
            }
            var settings = new List<SettingDefinition>();
            foreach (var item in JsonRead.Array(entry, "settings", type)?.Items ?? Array.Empty<JsonNode>())
            {
                var setting = item as JsonObject ?? throw item.Error($"expected the settings of {type} to be objects");
                string name = Required(setting, "name");
                var values = JsonRead.Array(setting, "values", type) ?? throw setting.Error($"expected setting {name} of {type} to list its \"values\"");
                var labels = new List<string>();
                foreach (var label in JsonRead.Array(setting, "labels", type)?.Items ?? Array.Empty<JsonNode>())
                    labels.Add((label as JsonString)?.Value ?? throw label.Error("expected labels to be strings"));
                var defaultValue = setting["default"] ?? throw setting.Error($"expected setting {name} of {type} to have a \"default\"");
                settings.Add(new SettingDefinition(name, defaultValue, new List<JsonNode>(values.Items), labels));
            }
            var synonyms = new List<string>();
            foreach (var synonym in JsonRead.Array(entry, "synonyms", type)?.Items ?? Array.Empty<JsonNode>())
                synonyms.Add((synonym as JsonString)?.Value ?? throw synonym.Error("expected synonyms to be strings"));
            return new NodeDefinition(type, Required(entry, "title"), JsonRead.String(entry, "category", type) ?? "",
                JsonRead.Int32(entry, "version", type) ?? 0, synonyms,
                JsonRead.Boolean(entry, "previewExpanded", type) ?? true,
                JsonRead.Int32(entry, "precision", type) ?? 0,
                JsonRead.Int32(entry, "previewMode", type) ?? 0,
                slots, variants, settings, JsonRead.Object(entry, "fields", type) ?? new JsonObject());
        }

        private static List<SlotDefinition> ReadSlots(JsonArray? list, string type)
        {
            var slots = new List<SlotDefinition>();
            foreach (var item in list?.Items ?? Array.Empty<JsonNode>())
            {
                var slot = item as JsonObject ?? throw item.Error($"expected the slots of {type} to be objects");
                string direction = Required(slot, "direction");
                if (direction != "input" && direction != "output") throw slot.Error($"expected \"direction\" of a {type} slot to be \"input\" or \"output\", found \"{direction}\"");
                var alternatives = new List<string>();
                foreach (var alternative in JsonRead.Array(slot, "alternativeTypes", type)?.Items ?? Array.Empty<JsonNode>())
                    alternatives.Add((alternative as JsonString)?.Value ?? throw alternative.Error("expected alternative slot types to be strings"));
                slots.Add(new SlotDefinition(
                    Required(slot, "type"),
                    alternatives,
                    JsonRead.Int32(slot, "id", type) ?? throw slot.Error($"expected a slot of {type} to have an \"id\""),
                    Required(slot, "name"),
                    JsonRead.String(slot, "shaderName", type) ?? Required(slot, "name"),
                    direction == "input" ? SlotDirection.Input : SlotDirection.Output,
                    (StageCapability)(JsonRead.Int32(slot, "stage", type) ?? 3),
                    JsonRead.Boolean(slot, "hidden", type) ?? false,
                    JsonRead.Object(slot, "fields", type) ?? new JsonObject()));
            }
            return slots;
        }

        private static string Required(JsonObject owner, string key) =>
            JsonRead.String(owner, key, null) ?? throw owner.Error($"expected the catalog entry to have a string \"{key}\"");

        private static NodeCatalog LoadEmbedded()
        {
            using var stream = typeof(NodeCatalog).Assembly.GetManifestResourceStream(ResourceName);
            if (stream != null)
            {
                using var reader = new StreamReader(stream);
                return Parse(reader.ReadToEnd(), ResourceName);
            }
            // Inside Unity, which does not embed resources: the editor resolves "Packages/<name>/..."
            // to the package's folder wherever it is installed (embedded, local or git package cache).
            string path = Path.GetFullPath(PackagePath);
            if (!File.Exists(path))
                throw new InvalidOperationException($"The node catalog is neither embedded in this build nor found at {PackagePath} ({path}).");
            return Load(path);
        }

        private const string PackagePath = "Packages/com.polimi.shaderevo/Editor/Core/Catalog/nodes.json";
    }
}
