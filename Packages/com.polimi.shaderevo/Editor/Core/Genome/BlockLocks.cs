#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Genome
{
    /// <summary>
    /// The blocks the user has locked: nothing that feeds them may change. Blocks are named as
    /// <c>shaderevo info</c> prints them (<see cref="OutputBlock.ShortName"/>: <c>BaseColor</c>, <c>NormalTS</c>).
    /// </summary>
    public sealed class BlockLocks
    {
        private readonly HashSet<string> names;

        /// <summary>Locks on the blocks named <paramref name="blockNames"/> (short names).</summary>
        public BlockLocks(IEnumerable<string> blockNames) => names = new HashSet<string>(blockNames, StringComparer.Ordinal);

        /// <summary>No block locked.</summary>
        public static BlockLocks None { get; } = new BlockLocks(Array.Empty<string>());

        /// <summary>The locked blocks' names, sorted.</summary>
        public IReadOnlyList<string> Names => names.OrderBy(n => n, StringComparer.Ordinal).ToList();

        /// <summary>Whether <paramref name="block"/> is locked.</summary>
        public bool IsLocked(OutputBlock block) => names.Contains(block.ShortName);

        /// <summary>The block names in <paramref name="text"/>: comma-separated, or <c>none</c> for none (as <c>--lock</c> takes them).</summary>
        public static IReadOnlyList<string> Split(string text) =>
            text.Trim().Equals("none", StringComparison.OrdinalIgnoreCase) ? Array.Empty<string>() : text.Split(',').Select(p => p.Trim()).ToList();

        /// <summary>
        /// <paramref name="names"/> (any letter case) spelled as the blocks of <paramref name="graphs"/>
        /// spell them, each once.
        /// </summary>
        /// <exception cref="ArgumentException">A name is not a block of any of the graphs; the message lists the blocks there are.</exception>
        public static IReadOnlyList<string> Resolve(IEnumerable<string> names, IEnumerable<GraphDocument> graphs)
        {
            var known = graphs.SelectMany(g => g.OutputBlocks).Select(b => b.ShortName).Distinct(StringComparer.Ordinal).ToList();
            var result = new List<string>();
            foreach (var name in names)
            {
                string? match = known.FirstOrDefault(k => k.Equals(name, StringComparison.OrdinalIgnoreCase));
                if (match == null)
                    throw new ArgumentException(name.Length == 0
                        ? "an empty block name cannot be locked; give block names separated by commas, or none"
                        : $"'{name}' is not a block of these graphs, so it cannot be locked; their blocks are {string.Join(", ", known)} (as shaderevo info prints them)");
                if (!result.Contains(match)) result.Add(match);
            }
            return result;
        }
    }
}
