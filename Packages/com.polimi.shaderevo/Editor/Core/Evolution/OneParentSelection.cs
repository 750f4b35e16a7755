#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>The selection of a "more like this" step: the one member the user liked, and no other.</summary>
    public sealed class OneParentSelection : ISelection
    {
        /// <inheritdoc />
        public (IReadOnlyList<Individual> Parents, bool ByUser) Select(Population population, IReadOnlyList<int>? chosen, Random random)
        {
            if (chosen == null || chosen.Count != 1) throw new EvolutionException("\"more like this\" breeds from one member: choose one");
            return (new[] { population.Chosen(chosen[0]) }, true);
        }
    }
}
