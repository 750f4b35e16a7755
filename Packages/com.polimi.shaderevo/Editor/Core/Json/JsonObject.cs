#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>A JSON object whose members keep the order they were read or added in.</summary>
    public sealed class JsonObject : JsonNode
    {
        private readonly List<KeyValuePair<string, JsonNode>> members;

        /// <summary>An empty object.</summary>
        public JsonObject() => members = new List<KeyValuePair<string, JsonNode>>();

        internal JsonObject(List<KeyValuePair<string, JsonNode>> parsed)
        {
            members = parsed;
            foreach (var member in parsed) member.Value.Attach(this);
        }

        /// <inheritdoc />
        public override JsonKind Kind => JsonKind.Object;

        /// <summary>The members in order.</summary>
        public IReadOnlyList<KeyValuePair<string, JsonNode>> Members => members;

        /// <summary>Number of members.</summary>
        public int Count => members.Count;

        /// <summary>The value of member <paramref name="name"/>, or null when absent.</summary>
        public JsonNode? this[string name] => Get(name);

        /// <summary>The value of member <paramref name="name"/>, or null when absent.</summary>
        public JsonNode? Get(string name)
        {
            int index = IndexOf(name);
            return index < 0 ? null : members[index].Value;
        }

        /// <summary>Position of member <paramref name="name"/>, or -1.</summary>
        public int IndexOf(string name)
        {
            for (int i = 0; i < members.Count; i++)
                if (string.Equals(members[i].Key, name, StringComparison.Ordinal)) return i;
            return -1;
        }

        /// <summary>Sets member <paramref name="name"/>: replaces it in place, or appends it when absent.</summary>
        public JsonObject Set(string name, JsonNode value)
        {
            int index = IndexOf(name);
            if (index >= 0)
            {
                if (ReferenceEquals(members[index].Value, value)) return this;
                JsonEditLog.Editing(this);
                members[index].Value.Detach();
                value.Attach(this);
                members[index] = new KeyValuePair<string, JsonNode>(name, value);
            }
            else
            {
                JsonEditLog.Editing(this);
                value.Attach(this);
                members.Add(new KeyValuePair<string, JsonNode>(name, value));
            }
            MarkChanged();
            return this;
        }

        /// <summary>Inserts member <paramref name="name"/> at <paramref name="index"/>; it must not exist yet.</summary>
        public void Insert(int index, string name, JsonNode value)
        {
            if (IndexOf(name) >= 0) throw new InvalidOperationException($"The object already has a member \"{name}\".");
            JsonEditLog.Editing(this);
            value.Attach(this);
            members.Insert(index, new KeyValuePair<string, JsonNode>(name, value));
            MarkChanged();
        }

        /// <summary>Removes member <paramref name="name"/>; returns whether it was there.</summary>
        public bool Remove(string name)
        {
            int index = IndexOf(name);
            if (index < 0) return false;
            JsonEditLog.Editing(this);
            members[index].Value.Detach();
            members.RemoveAt(index);
            MarkChanged();
            return true;
        }

        internal override object? SaveContent() => new List<KeyValuePair<string, JsonNode>>(members);

        internal override void RestoreContent(object? content)
        {
            members.Clear();
            members.AddRange((List<KeyValuePair<string, JsonNode>>)content!);
        }

        internal override IEnumerable<JsonNode> Children()
        {
            foreach (var member in members) yield return member.Value;
        }

        /// <inheritdoc />
        public override JsonNode Clone()
        {
            var copy = new List<KeyValuePair<string, JsonNode>>(members.Count);
            foreach (var member in members) copy.Add(new KeyValuePair<string, JsonNode>(member.Key, member.Value.Clone()));
            var clone = new JsonObject(copy);
            clone.CopySourceFrom(this);
            return clone;
        }
    }
}
