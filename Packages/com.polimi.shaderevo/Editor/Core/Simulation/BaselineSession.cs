#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Evolution.Baseline;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// The original tool's algorithm in memory (<see cref="BaselineBreeder"/>): a thumbs up marks a member
    /// for this generation; there is no thumbs down; a save changes nothing (the original kept no elites,
    /// and wrote every individual to disk anyway); the next generation is bred from the marks.
    /// </summary>
    public sealed class BaselineSession : ISimulatedSession
    {
        private readonly BaselineBreeder breeder;
        private readonly EvolutionSettings settings;
        private readonly Random random;
        private readonly List<int> marked = new List<int>();
        private BaselineGeneration generation;

        /// <summary>Starts from <paramref name="seeds"/>, grafting from <paramref name="library"/>, with <paramref name="settings"/>.</summary>
        public BaselineSession(NodeCatalog catalog, EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, IReadOnlyList<GraphDocument> library, Random random)
        {
            breeder = new BaselineBreeder(catalog, library);
            this.settings = settings.Clone();
            this.random = random;
            generation = breeder.Start(this.settings, seeds, random);
        }

        /// <inheritdoc />
        public IReadOnlyList<Individual> Members => generation.Population.Members;

        /// <inheritdoc />
        public int Step => generation.Population.Step;

        /// <inheritdoc />
        public bool TakesDownVotes => false;

        /// <inheritdoc />
        public void Up(int id)
        {
            Require(id);
            if (!marked.Contains(id)) marked.Add(id);
        }

        /// <inheritdoc />
        public void Down(int id) => throw new EvolutionException("the baseline has no thumbs down: the original tool only marks individuals");

        /// <inheritdoc />
        public void Save(int id) => Require(id);

        /// <inheritdoc />
        public void Next(IReadOnlyList<int>? parents)
        {
            generation = breeder.Next(generation, parents ?? marked, settings, random);
            marked.Clear();
        }

        private void Require(int id)
        {
            if (generation.Population.Member(id) == null) throw new EvolutionException($"#{id} is not in the population");
        }
    }
}
