#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>Removes one chosen individual: the replacement of a member whose shader Unity could not compile.</summary>
    public sealed class ChosenReplacement : IReplacement
    {
        private readonly int id;

        /// <summary>A replacement removing member <paramref name="id"/>.</summary>
        public ChosenReplacement(int id) => this.id = id;

        /// <inheritdoc />
        public IReadOnlyList<Individual> ChooseRemoved(IReadOnlyList<Individual> population, ISet<int> keep, int count, Random random)
        {
            var chosen = population.FirstOrDefault(m => m.Id == id) ?? throw new EvolutionException($"#{id} is not in the population");
            if (count != 1) throw new EvolutionException($"a chosen replacement makes room for one offspring, not {count}");
            if (chosen.Saved) throw new EvolutionException($"{chosen} is a saved elite, and saved elites are never removed");
            if (keep.Contains(id)) throw new EvolutionException($"{chosen} is a parent of this step and cannot be replaced by it");
            return new[] { chosen };
        }
    }
}
