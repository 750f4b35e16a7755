#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Moves a leaf of the genome (<see cref="Genome.GenomeView.Leaves"/>: an unconnected input's value,
    /// a block's own value, a Color node's color, a property default) a little within its range. The
    /// step is normal, its deviation a fraction of the range set by the strength.
    /// </summary>
    public sealed class PerturbConstantMutation : IMutation
    {
        /// <inheritdoc />
        public string Name => "perturb constant";

        /// <inheritdoc />
        public MutationOutcome Apply(MutationContext context)
        {
            var candidates = Candidates(context);
            if (candidates.Count == 0) return MutationOutcome.Unchanged;
            var leaf = candidates[context.Random.Next(candidates.Count)];
            string before = Describe(leaf.Value);
            Move(leaf, context.StepFraction(leaf.Node), context.Random);
            return MutationOutcome.Changed($"{Name}: {leaf.Description} {before} -> {Describe(leaf.Value)}");
        }

        /// <summary>
        /// The constants a constant mutation may move: the leaves of the blocks the policy and the locks allow, owned
        /// by nodes that feed only such blocks; a property default only when every node reading the property may
        /// change too. A constant reached from two blocks counts once, in the genome's order.
        /// </summary>
        internal static List<Leaf> Candidates(MutationContext context)
        {
            var touchable = new HashSet<GraphNode>(context.Nodes(MutationKind.Constant));
            var readers = context.Document.Nodes.Where(n => n.Kind == NodeKind.Property && context.Genome.BlocksFedBy(n).Count > 0)
                .ToLookup(n => n.PropertyId ?? "", StringComparer.Ordinal);
            return context.Blocks(MutationKind.Constant).SelectMany(b => context.Genome.Leaves(b))
                .Where(l => l.Node.Kind == NodeKind.Block || touchable.Contains(l.Node))
                .Where(l => l.Node.Kind != NodeKind.Property || readers[l.Node.PropertyId ?? ""].All(touchable.Contains))
                .GroupBy(l => (l.Owner, l.Key)).Select(g => g.First()).ToList();
        }

        /// <summary>Moves <paramref name="leaf"/>'s value by a normal step of deviation <paramref name="fraction"/> of its range, each component on its own (a colour's alpha stays).</summary>
        internal static void Move(Leaf leaf, double fraction, Random random) =>
            leaf.Owner.Set(leaf.Key, Perturb(leaf.Value, leaf.Low, leaf.High, leaf.Relative, fraction, random));

        private static JsonNode Perturb(JsonNode value, double low, double high, bool relative, double fraction, Random random)
        {
            if (value is JsonNumber number) return JsonNumber.FromFloat(Step(number.ToSingle(), low, high, relative, fraction, random));
            var result = new JsonObject();
            foreach (var member in ((JsonObject)value).Members)
            {
                // Alpha of a color stays as it is; the visible channels move.
                float component = ((JsonNumber)member.Value).ToSingle();
                result.Set(member.Key, member.Key == "a" ? JsonNumber.FromFloat(component) : JsonNumber.FromFloat(Step(component, low, high, relative, fraction, random)));
            }
            return result;
        }

        private static float Step(float value, double low, double high, bool relative, double fraction, Random random)
        {
            if (relative)
            {
                double reach = Math.Max(1.0, 2 * Math.Abs(value));
                low = value - reach;
                high = value + reach;
            }
            double sigma = fraction * (high - low);
            // Box-Muller from the one seeded generator.
            double u1 = 1.0 - random.NextDouble(), u2 = random.NextDouble();
            double gaussian = Math.Sqrt(-2.0 * Math.Log(u1)) * Math.Cos(2 * Math.PI * u2);
            double moved = Math.Min(high, Math.Max(low, value + gaussian * sigma));
            float result = (float)Math.Round(moved, 4);
            if (result == value) result = (float)Math.Min(high, Math.Max(low, value + (value + sigma <= high ? sigma : -sigma)));
            return result;
        }

        /// <summary>A constant's value for a record line: <c>0.5</c>, <c>(0.1, 0.2, 0.3, 1)</c>.</summary>
        internal static string Describe(JsonNode value) => value is JsonNumber number
            ? number.ToSingle().ToString("0.####", CultureInfo.InvariantCulture)
            : "(" + string.Join(", ", ((JsonObject)value).Members.Select(m => ((JsonNumber)m.Value).ToSingle().ToString("0.####", CultureInfo.InvariantCulture))) + ")";
    }
}
