#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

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

        /// <summary>Whether <paramref name="document"/> was written before Shader Graph 14, which added m_DismissedVersion to every node.</summary>
        public static bool BeforeShaderGraph14(GraphDocument document) =>
            document.Nodes.First(n => n.TypeName.StartsWith("UnityEditor.", StringComparison.Ordinal)).Json["m_DismissedVersion"] == null;

        /// <summary>
        /// What of <paramref name="parent"/>'s text of the block's inputs <paramref name="child"/> lacks, holds
        /// with another value, or in another order: for a parent written before Shader Graph 14, whose
        /// offspring are written as Unity 2022.3 re-saves it (members are added, none lost or changed; slot
        /// defaults are refreshed from the node's code, and versions may rise).
        /// </summary>
        public static List<string> Lost(GraphDocument parent, GraphDocument child, string block)
        {
            var lost = new List<string>();
            var genome = new GenomeView(parent);
            var found = genome.Blocks.Single(b => b.ShortName == block);
            var objects = new List<GraphObject> { found.Slot };
            foreach (var node in genome.Subtree(found))
            {
                objects.Add(node);
                objects.AddRange(node.Slots);
            }
            foreach (var theirs in objects)
            {
                var mine = child.FindObject(theirs.Id);
                if (mine == null)
                {
                    lost.Add($"{theirs} is gone");
                    continue;
                }
                var keys = mine.Json.Members.Select(m => m.Key).ToList();
                int previous = -1;
                foreach (var member in theirs.Json.Members)
                {
                    // A slot's default is its node's code's: Unity refreshes it when it loads the graph.
                    if (theirs is GraphSlot && member.Key == "m_DefaultValue") continue;
                    int index = keys.IndexOf(member.Key);
                    // A version may rise: Unity runs the node type's upgrade on load (checked in UnityResaveTests).
                    bool same = index >= 0 && (mine.Json[member.Key]!.ToString() == member.Value.ToString()
                        || member.Key == "m_SGVersion" && mine.Json[member.Key] is JsonNumber now && member.Value is JsonNumber was && now.ToDouble() > was.ToDouble());
                    if (!same || index < previous) lost.Add($"{theirs} {member.Key}");
                    previous = Math.Max(previous, index);
                }
                if (theirs is GraphSlot slot && parent.EdgeInto(slot.Reference)?.ToString() != child.EdgeInto(slot.Reference)?.ToString()) lost.Add($"edge into {theirs}");
            }
            return lost;
        }
    }
}
