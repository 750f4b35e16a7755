#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Tests.Support
{
    /// <summary>The exact text of everything that feeds a block: what a lock keeps byte for byte.</summary>
    internal static class BlockText
    {
        /// <summary>The block's slot, its edge, and every node upstream with its slots and their edges, by id.</summary>
        public static string Of(GraphDocument document, string block)
        {
            var genome = new GenomeView(document);
            var found = genome.Blocks.Single(b => b.ShortName == block);
            var parts = new List<string> { found.Slot.Json.ToString(), document.EdgeInto(found.Slot.Reference)?.ToString() ?? "" };
            foreach (var node in genome.Subtree(found).OrderBy(n => n.Id, StringComparer.Ordinal))
            {
                parts.Add(node.Json.ToString());
                foreach (var slot in node.Slots)
                    parts.Add(slot.Json + " <- " + (document.EdgeInto(slot.Reference)?.ToString() ?? ""));
            }
            return string.Join("\n", parts);
        }
    }
}
