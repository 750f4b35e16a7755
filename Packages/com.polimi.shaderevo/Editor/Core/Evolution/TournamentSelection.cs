#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// Tournament selection on the users' scores: each parent is the best of <see cref="Size"/>
    /// individuals drawn at random without replacement (ties broken at random); a parent already
    /// chosen does not enter the next tournament, so the parents are distinct.
    /// </summary>
    public sealed class TournamentSelection : ISelection
    {
        /// <summary>A tournament of <paramref name="size"/> individuals.</summary>
        public TournamentSelection(int size)
        {
            if (size < 1) throw new ArgumentOutOfRangeException(nameof(size), "a tournament needs at least one individual");
            Size = size;
        }

        /// <summary>How many individuals each tournament compares.</summary>
        public int Size { get; }

        /// <inheritdoc />
        public IReadOnlyList<Individual> Select(IReadOnlyList<Individual> population, int count, Random random)
        {
            if (count > population.Count) throw new ArgumentException($"cannot pick {count} distinct parents from {population.Count} individuals", nameof(count));
            var chosen = new List<Individual>();
            for (int i = 0; i < count; i++)
            {
                var entrants = population.Where(x => !chosen.Contains(x)).ToList();
                var drawn = new List<Individual>();
                for (int j = 0; j < Math.Min(Size, entrants.Count); j++)
                {
                    int pick = random.Next(entrants.Count - j);
                    drawn.Add(entrants[pick]);
                    // Swap the drawn one out of the remaining range: draws without replacement.
                    entrants[pick] = entrants[entrants.Count - j - 1];
                    entrants[entrants.Count - j - 1] = drawn[j];
                }
                int best = drawn.Max(x => x.Score);
                var tied = drawn.Where(x => x.Score == best).ToList();
                chosen.Add(tied[random.Next(tied.Count)]);
            }
            return chosen;
        }
    }
}
