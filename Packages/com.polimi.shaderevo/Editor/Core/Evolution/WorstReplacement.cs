#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// Replacement that makes the votes count: the lowest-scored members leave first, among those that are
    /// neither saved elites nor kept for this step (its parents), and never the best-scored member. Members
    /// are put in an order drawn from the session's generator and then sorted by score (a stable sort), so
    /// ties, among those who leave and for the best-scored member, are broken at random; when the top
    /// score is already held by an elite or a parent, no other member needs that protection.
    /// </summary>
    public sealed class WorstReplacement : IReplacement
    {
        /// <inheritdoc />
        public IReadOnlyList<Individual> ChooseRemoved(IReadOnlyList<Individual> population, ISet<int> keep, int count, Random random)
        {
            var candidates = Candidates(population, keep, random);
            if (candidates.Count < count)
                throw new EvolutionException(
                    $"cannot make room for {count} offspring: only {candidates.Count} individuals may be removed " +
                    $"({population.Count(x => x.Saved)} are saved elites, the rest are this step's parents or its best-scored member); save fewer elites or make fewer offspring");
            return candidates.Take(count).ToList();
        }

        /// <summary>How many members this rule may remove (the same count whatever the draw).</summary>
        public static int Removable(IReadOnlyList<Individual> population, ISet<int> keep)
        {
            int free = population.Count(x => !x.Saved && !keep.Contains(x.Id));
            return free - (BestNeedsProtection(population, keep) ? 1 : 0);
        }

        /// <summary>The members that may leave, lowest score first, ties in an order drawn from <paramref name="random"/>.</summary>
        private static List<Individual> Candidates(IReadOnlyList<Individual> population, ISet<int> keep, Random random)
        {
            var order = population.ToList();
            // Fisher–Yates: one draw per member, so the same generator state gives the same order.
            for (int i = order.Count - 1; i > 0; i--)
            {
                int j = random.Next(i + 1);
                (order[i], order[j]) = (order[j], order[i]);
            }
            var ranked = order.OrderBy(x => x.Score).ToList();
            var free = ranked.Where(x => !x.Saved && !keep.Contains(x.Id)).ToList();
            // The best-scored: the last of the top score in the drawn order.
            if (BestNeedsProtection(population, keep)) free.Remove(free[free.Count - 1]);
            return free;
        }

        /// <summary>Whether no saved or kept member holds the top score, so one of the others must stay for it.</summary>
        private static bool BestNeedsProtection(IReadOnlyList<Individual> population, ISet<int> keep)
        {
            if (population.Count == 0) return false;
            int top = population.Max(x => x.Score);
            return !population.Any(x => x.Score == top && (x.Saved || keep.Contains(x.Id)));
        }
    }
}
