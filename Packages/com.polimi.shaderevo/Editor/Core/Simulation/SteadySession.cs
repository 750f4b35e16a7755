#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// ShaderEvo's steady-state algorithm in memory, as <see cref="Session.EvolutionSession"/> runs it
    /// without the files: <see cref="Breeder"/> steps, votes that stay on the members, saved elites.
    /// </summary>
    public sealed class SteadySession : ISimulatedSession
    {
        private readonly Breeder breeder;
        private readonly EvolutionSettings settings;
        private readonly Population population;
        private readonly Random random;

        /// <summary>Starts from <paramref name="seeds"/> with <paramref name="settings"/>; the preview check renders with <paramref name="judge"/>.</summary>
        public SteadySession(NodeCatalog catalog, EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, PreviewJudge judge, Random random)
        {
            breeder = new Breeder(catalog, null, judge);
            this.settings = settings.Clone();
            this.random = random;
            population = breeder.Start(this.settings, seeds, random).Population;
        }

        /// <inheritdoc />
        public IReadOnlyList<Individual> Members => population.Members;

        /// <inheritdoc />
        public int Step => population.Step;

        /// <inheritdoc />
        public bool TakesDownVotes => true;

        /// <inheritdoc />
        public void Up(int id) => Member(id).Rate(Vote.Up);

        /// <inheritdoc />
        public void Down(int id) => Member(id).Rate(Vote.Down);

        /// <inheritdoc />
        public void Save(int id) => Member(id).AddSavedTo("(simulated)");

        /// <inheritdoc />
        public void Next(IReadOnlyList<int>? parents) => breeder.Step(population, settings, parents, random);

        private Individual Member(int id) => population.Member(id) ?? throw new EvolutionException($"#{id} is not in the population");
    }
}
