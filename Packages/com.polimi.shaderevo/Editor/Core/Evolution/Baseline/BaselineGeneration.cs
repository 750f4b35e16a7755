#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution.Baseline
{
    /// <summary>One generation of the baseline: its population and each member's constant ranges.</summary>
    public sealed class BaselineGeneration
    {
        /// <summary>A generation of <paramref name="population"/> with <paramref name="genes"/> by member id.</summary>
        public BaselineGeneration(Population population, IReadOnlyDictionary<int, ConstantGenes> genes)
        {
            Population = population;
            Genes = genes;
        }

        /// <summary>The members (all of them new, except at the start), with the session's records and ids.</summary>
        public Population Population { get; }

        /// <summary>Each member's range genes, by id.</summary>
        public IReadOnlyDictionary<int, ConstantGenes> Genes { get; }
    }
}
