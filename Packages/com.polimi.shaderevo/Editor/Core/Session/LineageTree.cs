#nullable enable
using System.Collections.Generic;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// The ancestry of an individual as an indented tree: each individual with its birth step and
    /// score, the operations that made it from the parents listed under it. An ancestor reached twice
    /// is printed once and referred to afterwards, so the tree stays as small as the lineage.
    /// </summary>
    public static class LineageTree
    {
        /// <summary>The tree of <paramref name="id"/> from <paramref name="records"/> (every individual the session had).</summary>
        public static string Render(IReadOnlyCollection<Individual> records, IReadOnlyCollection<int> members, int id)
        {
            var byId = records.ToDictionary(r => r.Id);
            var text = new StringBuilder();
            Append(text, byId, new HashSet<int>(members), id, "", "", new HashSet<int>());
            return text.ToString();
        }

        private static void Append(StringBuilder text, Dictionary<int, Individual> byId, HashSet<int> members, int id, string lead, string indent, HashSet<int> printed)
        {
            if (!byId.TryGetValue(id, out var individual))
            {
                text.Append(lead).Append('#').Append(id).Append(" (no record)\n");
                return;
            }
            text.Append(lead).Append(Describe(individual, members.Contains(id)));
            if (!printed.Add(id) && individual.Parents.Count > 0)
            {
                text.Append(" (ancestry shown above)\n");
                return;
            }
            text.Append('\n');
            foreach (var operation in individual.Operations) text.Append(indent).Append(individual.Parents.Count > 0 ? "│ " : "  ").Append(operation).Append('\n');
            for (int i = 0; i < individual.Parents.Count; i++)
            {
                bool last = i == individual.Parents.Count - 1;
                Append(text, byId, members, individual.Parents[i], indent + (last ? "└─ " : "├─ "), indent + (last ? "   " : "│  "), printed);
            }
        }

        private static string Describe(Individual individual, bool member)
        {
            var parts = new List<string> { "born in step " + individual.Born, "score " + individual.Score };
            if (individual.Saved) parts.Add("saved");
            if (!member) parts.Add("removed");
            return $"#{individual.Id} ({string.Join(", ", parts)})";
        }
    }
}
