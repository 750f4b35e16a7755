#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>A stock Shader Graph node type exactly as Shader Graph 14 serializes a fresh node of it.</summary>
    public sealed class NodeDefinition
    {
        internal NodeDefinition(string typeName, string title, string category, int version, IReadOnlyList<string> synonyms,
            bool previewExpanded, int precision, int previewMode, IReadOnlyList<SlotDefinition> slots,
            IReadOnlyList<SlotVariant> slotVariants, IReadOnlyList<SettingDefinition> settings, JsonObject fields)
        {
            SlotVariants = slotVariants;
            TypeName = typeName;
            Title = title;
            Category = category;
            Version = version;
            Synonyms = synonyms;
            PreviewExpanded = previewExpanded;
            Precision = precision;
            PreviewMode = previewMode;
            Slots = slots;
            Settings = settings;
            Fields = fields;
        }

        /// <summary>C# full type name (<c>m_Type</c>).</summary>
        public string TypeName { get; }

        /// <summary>The type name without its namespace.</summary>
        public string ShortTypeName => TypeName.Substring(TypeName.LastIndexOf('.') + 1);

        /// <summary>The node's title (<c>m_Name</c> of a fresh node).</summary>
        public string Title { get; }

        /// <summary>The node menu path, e.g. <c>Math/Basic</c>.</summary>
        public string Category { get; }

        /// <summary>The <c>m_SGVersion</c> a new node is written with.</summary>
        public int Version { get; }

        /// <summary>Search synonyms, as the node writes them.</summary>
        public IReadOnlyList<string> Synonyms { get; }

        /// <summary><c>m_PreviewExpanded</c> of a fresh node.</summary>
        public bool PreviewExpanded { get; }

        /// <summary><c>m_Precision</c> of a fresh node.</summary>
        public int Precision { get; }

        /// <summary><c>m_PreviewMode</c> of a fresh node.</summary>
        public int PreviewMode { get; }

        /// <summary>Slots in the order Unity writes them.</summary>
        public IReadOnlyList<SlotDefinition> Slots { get; }

        /// <summary>Other slot layouts, chosen by settings; the first that matches a node applies.</summary>
        public IReadOnlyList<SlotVariant> SlotVariants { get; }

        /// <summary>The slots a node with JSON <paramref name="node"/> should have, given its settings.</summary>
        public IReadOnlyList<SlotDefinition> SlotsFor(JsonObject node)
        {
            foreach (var variant in SlotVariants)
                if (variant.Matches(node)) return variant.Slots;
            return Slots;
        }

        /// <summary>The member of <paramref name="json"/> at <paramref name="path"/> (a name, or a dotted path such as <c>m_Conversion.from</c>), or null.</summary>
        public static JsonNode? At(JsonObject json, string path)
        {
            JsonNode? node = json;
            foreach (var part in path.Split('.')) node = (node as JsonObject)?[part];
            return node;
        }

        /// <summary>User-changeable settings.</summary>
        public IReadOnlyList<SettingDefinition> Settings { get; }

        /// <summary>All node-specific members of a fresh node, in order, with their defaults.</summary>
        public JsonObject Fields { get; }

        /// <summary>The slot with id <paramref name="id"/>, or null.</summary>
        public SlotDefinition? FindSlot(int id)
        {
            foreach (var slot in Slots)
                if (slot.Id == id) return slot;
            return null;
        }

        /// <summary>The setting named <paramref name="name"/>, or null.</summary>
        public SettingDefinition? FindSetting(string name)
        {
            foreach (var setting in Settings)
                if (setting.Name == name) return setting;
            return null;
        }

        /// <inheritdoc />
        public override string ToString() => $"{Title} ({ShortTypeName})";
    }
}
