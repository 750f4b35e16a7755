#nullable enable
namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// Interns member names while parsing: Shader Graph files repeat a few hundred keys thousands of
    /// times, so each distinct key is allocated once per table.
    /// </summary>
    public sealed class NameTable
    {
        private string?[] entries = new string?[256];
        private int count;

        /// <summary>The interned string equal to <c>text[start, start + length)</c>.</summary>
        public string Get(string text, int start, int length)
        {
            int hash = Hash(text, start, length);
            int mask = entries.Length - 1;
            for (int slot = hash & mask; ; slot = (slot + 1) & mask)
            {
                string? entry = entries[slot];
                if (entry == null)
                {
                    string name = text.Substring(start, length);
                    entries[slot] = name;
                    if (++count * 2 > entries.Length) Grow();
                    return name;
                }
                if (entry.Length == length && string.CompareOrdinal(entry, 0, text, start, length) == 0) return entry;
            }
        }

        private void Grow()
        {
            var old = entries;
            entries = new string?[old.Length * 2];
            int mask = entries.Length - 1;
            foreach (var name in old)
            {
                if (name == null) continue;
                int slot = Hash(name, 0, name.Length) & mask;
                while (entries[slot] != null) slot = (slot + 1) & mask;
                entries[slot] = name;
            }
        }

        private static int Hash(string text, int start, int length)
        {
            // Length and the last characters tell Shader Graph's keys apart well enough ("m_" starts
            // most of them); the table compares whole names anyway.
            unchecked
            {
                if (length == 0) return 0;
                uint h = (uint)length * 2654435761u;
                h = (h ^ text[start + length - 1]) * 16777619;
                if (length > 1) h = (h ^ text[start + length - 2]) * 16777619;
                if (length > 2) h = (h ^ text[start + length / 2]) * 16777619;
                if (length > 3) h = (h ^ text[start + 2]) * 16777619;
                return (int)(h ^ (h >> 15));
            }
        }
    }
}
