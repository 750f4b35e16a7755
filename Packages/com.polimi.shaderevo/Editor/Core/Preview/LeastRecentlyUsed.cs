#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Preview
{
    /// <summary>
    /// A cache of at most <see cref="Capacity"/> entries that forgets the one used longest ago when full. The look check
    /// keeps previews in one: a session tries thousands of candidates, each preview about 0.1 MB with its derived
    /// images, and what it needs again is the members' and the current step's.
    /// </summary>
    public sealed class LeastRecentlyUsed<TKey, TValue> where TKey : notnull
    {
        private readonly Dictionary<TKey, LinkedListNode<(TKey Key, TValue Value)>> entries;
        private readonly LinkedList<(TKey Key, TValue Value)> order = new LinkedList<(TKey, TValue)>();

        /// <summary>A cache of at most <paramref name="capacity"/> entries (at least 1), its keys compared by <paramref name="comparer"/>.</summary>
        public LeastRecentlyUsed(int capacity, IEqualityComparer<TKey>? comparer = null)
        {
            if (capacity < 1) throw new ArgumentOutOfRangeException(nameof(capacity), capacity, "a cache holds at least one entry");
            Capacity = capacity;
            entries = new Dictionary<TKey, LinkedListNode<(TKey, TValue)>>(comparer ?? EqualityComparer<TKey>.Default);
        }

        /// <summary>The most entries kept.</summary>
        public int Capacity { get; }

        /// <summary>The entries kept now.</summary>
        public int Count => entries.Count;

        /// <summary>The value kept for <paramref name="key"/>, which becomes the most recently used; false when none is kept.</summary>
        public bool TryGet(TKey key, out TValue value)
        {
            if (!entries.TryGetValue(key, out var node))
            {
                value = default!;
                return false;
            }
            order.Remove(node);
            order.AddFirst(node);
            value = node.Value.Value;
            return true;
        }

        /// <summary>Keeps <paramref name="value"/> for <paramref name="key"/> as the most recently used, forgetting the least recently used entry if the cache is full.</summary>
        public void Set(TKey key, TValue value)
        {
            if (entries.TryGetValue(key, out var known)) order.Remove(known);
            else if (entries.Count == Capacity)
            {
                entries.Remove(order.Last!.Value.Key);
                order.RemoveLast();
            }
            entries[key] = order.AddFirst((key, value));
        }
    }
}
