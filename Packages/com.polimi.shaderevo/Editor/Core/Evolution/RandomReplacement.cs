#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// Steady-state replacement as in the paper: the individuals removed are drawn at random among
    /// those that are neither saved elites nor kept for this step (its parents and new offspring).
    /// </summary>
    public sealed class RandomReplacement : IReplacement
    {
        /// <inheritdoc />
        public IReadOnlyList<Individual> ChooseRemoved(IReadOnlyList<Individual> population, ISet<int> keep, int count, Random random)
        {
            var candidates = population.Where(x => !x.Saved && !keep.Contains(x.Id)).ToList();
            if (candidates.Count < count)
                throw new EvolutionException(
                    $"cannot make room for {count} offspring: only {candidates.Count} individuals may be removed " +
                    $"({population.Count(x => x.Saved)} are saved elites, the rest are this step's parents); save fewer elites or make fewer offspring");
            var removed = new List<Individual>();
            for (int i = 0; i < count; i++)
            {
                int pick = random.Next(candidates.Count);
                removed.Add(candidates[pick]);
                candidates.RemoveAt(pick);
            }
            return removed;
        }
    }
}
