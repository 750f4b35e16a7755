#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>Picks parents from the population.</summary>
    public interface ISelection
    {
        /// <summary><paramref name="count"/> distinct parents from <paramref name="population"/>.</summary>
        IReadOnlyList<Individual> Select(IReadOnlyList<Individual> population, int count, Random random);
    }
}
