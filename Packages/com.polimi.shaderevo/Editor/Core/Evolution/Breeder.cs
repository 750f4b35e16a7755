#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// One steady-state step: two parents (the user's, or by tournament), crossover and mutation make
    /// the offspring, which take the places of individuals removed at random among those neither
    /// saved, nor parents of this step, nor new. Every draw comes from the one random generator given.
    /// </summary>
    public sealed class Breeder
    {
        private readonly NodeCatalog catalog;
        private readonly SubtreeCrossover crossover;
        private readonly IReplacement replacement;

        /// <summary>A breeder using <paramref name="catalog"/>'s nodes and <paramref name="replacement"/> (random by default).</summary>
        public Breeder(NodeCatalog catalog, IReplacement? replacement = null)
        {
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            crossover = new SubtreeCrossover(catalog);
            this.replacement = replacement ?? new RandomReplacement();
        }

        /// <summary>
        /// Breeds one step into <paramref name="population"/> with <paramref name="settings"/>; parents
        /// are <paramref name="chosenParents"/> (two distinct members) or, when null, picked by tournament.
        /// </summary>
        /// <exception cref="EvolutionException">The parents are not two distinct members, or there is no room.</exception>
        public StepOutcome Step(Population population, EvolutionSettings settings, IReadOnlyList<int>? chosenParents, Random random)
        {
            var problems = settings.Problems();
            if (problems.Count > 0) throw new EvolutionException("cannot breed: " + string.Join("; ", problems));
            if (population.Members.Count < 2) throw new EvolutionException("cannot breed: the population has fewer than two individuals");
            IReadOnlyList<Individual> parents;
            if (chosenParents != null)
            {
                if (chosenParents.Count != 2 || chosenParents[0] == chosenParents[1])
                    throw new EvolutionException("choose two different parents");
                parents = chosenParents.Select(id => population.Member(id)
                    ?? throw new EvolutionException($"#{id} is not in the population (members: {string.Join(", ", population.Members.Select(m => m.Id))})")).ToList();
            }
            else
                parents = new TournamentSelection(Math.Min(settings.TournamentSize, population.Members.Count)).Select(population.Members, 2, random);

            // Choose who leaves first, so a step that cannot make room changes nothing.
            var keep = new HashSet<int>(parents.Select(p => p.Id));
            var removed = replacement.ChooseRemoved(population.Members, keep, settings.OffspringPerStep, random);

            int step = population.Step + 1;
            var offspring = new List<Individual>();
            var mutator = settings.MutationsPerOffspring > 0 ? MutatorFor(settings) : null;
            while (offspring.Count < settings.OffspringPerStep)
            {
                var (first, second, exchanged) = crossover.Cross(parents[0].Document!, parents[1].Document!, random);
                foreach (var (child, own, other) in new[] { (first, parents[0], parents[1]), (second, parents[1], parents[0]) })
                {
                    if (offspring.Count == settings.OffspringPerStep) break;
                    var operations = new List<string>
                    {
                        exchanged.Count == 0 ? $"crossover of {own} with {other}: no subtree could be exchanged" : $"crossover of {own} with {other} (keeps {own}'s target)",
                    };
                    operations.AddRange(exchanged);
                    var document = child;
                    if (mutator != null)
                    {
                        var (mutated, lines) = mutator.Mutate(child, settings.MutationsPerOffspring, settings.Strength, random);
                        document = mutated;
                        operations.AddRange(lines);
                    }
                    offspring.Add(new Individual(population.TakeId(), document, new[] { own.Id, other.Id }, operations, step));
                }
            }
            for (int i = 0; i < offspring.Count; i++) population.Replace(removed[i], offspring[i]);
            foreach (var gone in removed) gone.Document = null;
            population.Step = step;
            return new StepOutcome(step, parents.Select(p => p.Id).ToList(), chosenParents != null, offspring.Select(o => o.Id).ToList(), removed.Select(r => r.Id).ToList());
        }

        /// <summary>
        /// The first population: each seed unchanged, then mutated variants of the seeds in turn until
        /// <see cref="EvolutionSettings.PopulationSize"/>; or, for a random start, random graphs.
        /// </summary>
        /// <param name="settings">Population size, start mode, mutation settings.</param>
        /// <param name="seeds">The seed graphs (multi-JSON: upgrade legacy seeds first) with the names to record.</param>
        /// <param name="random">The session's random generator.</param>
        public Population Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random)
        {
            var problems = settings.Problems();
            if (problems.Count > 0) throw new EvolutionException("cannot start: " + string.Join("; ", problems));
            var population = new Population();
            if (settings.Start == StartMode.Random)
            {
                var graphs = new RandomGraphs(catalog);
                string kind = $"random {(settings.Lit ? "lit" : "unlit")} {RenderPipelineNames.Display(settings.Pipeline)} graph";
                for (int i = 0; i < settings.PopulationSize; i++)
                    population.Add(new Individual(population.TakeId(), graphs.Create(settings.Lit, "Random.shadergraph", random, settings.Pipeline), Array.Empty<int>(), new[] { kind }, 0));
                return population;
            }
            if (seeds.Count == 0) throw new EvolutionException("cannot start: a seeded start needs at least one seed graph");
            if (seeds.Count > settings.PopulationSize)
                throw new EvolutionException($"cannot start: {seeds.Count} seeds do not fit in a population of {settings.PopulationSize}");
            foreach (var seed in seeds)
                population.Add(new Individual(population.TakeId(), seed.Document, Array.Empty<int>(), new[] { "seed " + seed.Name }, 0));
            var seedMembers = population.Members.ToList();
            // A variant identical to its seed would be a wasted place: at least one mutation.
            var mutator = MutatorFor(settings);
            for (int i = 0; population.Members.Count < settings.PopulationSize; i++)
            {
                var parent = seedMembers[i % seedMembers.Count];
                var (child, lines) = mutator.Mutate(parent.Document!, Math.Max(1, settings.MutationsPerOffspring), settings.Strength, random);
                var operations = new List<string> { $"variant of {parent}" };
                operations.AddRange(lines);
                population.Add(new Individual(population.TakeId(), child, new[] { parent.Id }, operations, 0));
            }
            return population;
        }

        private Mutator MutatorFor(EvolutionSettings settings) =>
            new Mutator(StandardMutations.Create(catalog, settings.Expansion ? settings.ExpansionProbability : 0), catalog);
    }
}
