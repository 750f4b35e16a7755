#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>Decides which individuals leave the population to make room for offspring.</summary>
    public interface IReplacement
    {
        /// <summary>
        /// <paramref name="count"/> individuals of <paramref name="population"/> to remove, none of them in
        /// <paramref name="keep"/>.
        /// </summary>
        /// <exception cref="EvolutionException">Fewer than <paramref name="count"/> may be removed.</exception>
        IReadOnlyList<Individual> ChooseRemoved(IReadOnlyList<Individual> population, ISet<int> keep, int count, Random random);
    }
}
