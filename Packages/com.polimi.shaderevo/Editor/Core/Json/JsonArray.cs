#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>A JSON array.</summary>
    public sealed class JsonArray : JsonNode
    {
        private readonly List<JsonNode> items;

        /// <summary>An empty array.</summary>
        public JsonArray() => items = new List<JsonNode>();

        internal JsonArray(List<JsonNode> parsed)
        {
            items = parsed;
            foreach (var item in parsed) item.Attach(this);
        }

        /// <inheritdoc />
        public override JsonKind Kind => JsonKind.Array;

        /// <summary>The elements in order.</summary>
        public IReadOnlyList<JsonNode> Items => items;

        /// <summary>Number of elements.</summary>
        public int Count => items.Count;

        /// <summary>Element <paramref name="index"/>.</summary>
        public JsonNode this[int index] => items[index];

        /// <summary>Appends an element.</summary>
        public void Add(JsonNode item) => Insert(items.Count, item);

        /// <summary>Inserts an element at <paramref name="index"/>.</summary>
        public void Insert(int index, JsonNode item)
        {
            JsonEditLog.Editing(this);
            item.Attach(this);
            items.Insert(index, item);
            MarkChanged();
        }

        /// <summary>Removes the element at <paramref name="index"/>.</summary>
        public void RemoveAt(int index)
        {
            JsonEditLog.Editing(this);
            items[index].Detach();
            items.RemoveAt(index);
            MarkChanged();
        }

        /// <summary>Reorders the elements with <paramref name="comparison"/> (stable); marks the array changed only if the order changes.</summary>
        public void Sort(System.Comparison<JsonNode> comparison)
        {
            var sorted = new List<JsonNode>(items);
            StableSort(sorted, comparison);
            bool same = true;
            for (int i = 0; i < sorted.Count && same; i++) same = ReferenceEquals(sorted[i], items[i]);
            if (same) return;
            JsonEditLog.Editing(this);
            items.Clear();
            items.AddRange(sorted);
            MarkChanged();
        }

        private static void StableSort(List<JsonNode> list, System.Comparison<JsonNode> comparison)
        {
            // List.Sort is not stable; ties keep their original order through the index.
            var order = new List<KeyValuePair<JsonNode, int>>(list.Count);
            for (int i = 0; i < list.Count; i++) order.Add(new KeyValuePair<JsonNode, int>(list[i], i));
            order.Sort((a, b) =>
            {
                int c = comparison(a.Key, b.Key);
                return c != 0 ? c : a.Value.CompareTo(b.Value);
            });
            for (int i = 0; i < list.Count; i++) list[i] = order[i].Key;
        }

        internal override object? SaveContent() => new List<JsonNode>(items);

        internal override void RestoreContent(object? content)
        {
            items.Clear();
            items.AddRange((List<JsonNode>)content!);
        }

        internal override IEnumerable<JsonNode> Children() => items;

        /// <inheritdoc />
        public override JsonNode Clone()
        {
            var copy = new List<JsonNode>(items.Count);
            foreach (var item in items) copy.Add(item.Clone());
            var clone = new JsonArray(copy);
            clone.CopySourceFrom(this);
            return clone;
        }
    }
}
