#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// ShaderEvo's steady state: each step takes two parents (the user's, or by tournament on the scores),
    /// makes the offspring by subtree crossover and mutation, and puts them in the places of members the
    /// replacement rule chooses (<see cref="SteadyOptions.Replacement"/>: by default drawn at random) among
    /// those neither saved, nor parents of this step. A "more like this" step (<see cref="BreedLike"/>) breeds
    /// mutated copies of one member instead. No offspring copies a graph of the population, none is invalid,
    /// and, with the look check, none shows nothing or looks like another.
    /// </summary>
    public sealed class SteadyScheme : IBreedingScheme, IMoreLikeThis
    {
        private readonly NodeCatalog catalog;
        private readonly SubtreeCrossover crossover;
        private readonly IReadOnlyList<IOffspringFilter> stepFilters;
        private readonly IReadOnlyList<IOffspringFilter> startFilters;
        private readonly IReadOnlyList<IOffspringFilter> randomFilters;
        private readonly IOffspringScreen? screen;
        private Mutator? cachedMutator;
        private double mutatorExpansion;
        private bool mutatorJitters;
        private readonly JitterConstantsMutation jitter = new JitterConstantsMutation { Scale = JitterStep.Initial };

        /// <summary>
        /// The steady state with <paramref name="catalog"/>'s nodes; <paramref name="lookCheck"/>, when given, turns
        /// down offspring whose previews would waste a tile (while the settings' look check is on), and
        /// <paramref name="screen"/>, when given, chooses a step's offspring among several candidates each (while the settings' <see cref="SteadyOptions.Screen"/> is on).
        /// </summary>
        public SteadyScheme(NodeCatalog catalog, IOffspringFilter? lookCheck, IOffspringScreen? screen = null)
        {
            this.screen = screen;
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            // Operators build valid graphs; each offspring is validated once, after all of them.
            crossover = new SubtreeCrossover(catalog, validates: false);
            var copy = new CopyFilter();
            var look = lookCheck == null ? Array.Empty<IOffspringFilter>() : new[] { lookCheck };
            stepFilters = new IOffspringFilter[] { copy, new ValidityFilter(catalog) }.Concat(look).ToList();
            // The first population's variants are validated as they are mutated, and random graphs are valid and varied by construction.
            startFilters = new IOffspringFilter[] { copy }.Concat(look).ToList();
            randomFilters = new IOffspringFilter[] { copy };
        }

        /// <inheritdoc />
        public SessionMode Mode => SessionMode.Steady;

        /// <inheritdoc />
        public ParentChoice ParentChoice => ParentChoice.Two;

        /// <inheritdoc />
        public bool TakesDownVotes => true;

        /// <inheritdoc />
        public bool KeepsRanges => false;

        /// <inheritdoc />
        public IReadOnlyList<string> Problems(EvolutionSettings settings) => settings.Problems().Concat(settings.Steady.Problems(settings.PopulationSize)).ToList();

        /// <summary>
        /// The first population: each seed unchanged, then mutated variants of the seeds in turn until the
        /// population size, each different from every member before it; or, for a random start, distinct random graphs.
        /// </summary>
        public (Population Population, StepOutcome Outcome) Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random)
        {
            EvolutionSettings.Require(Problems(settings), "cannot start");
            var population = new Population();
            if (settings.Start == StartMode.Random) return StartRandom(population, settings, random);
            if (seeds.Count == 0) throw new EvolutionException("cannot start: a seeded start needs at least one seed graph");
            if (seeds.Count > settings.PopulationSize)
                throw new EvolutionException($"cannot start: {seeds.Count} seeds do not fit in a population of {settings.PopulationSize}");
            var locks = new BlockLocks(settings.Steady.Locks);
            var round = new BreedingRound(population, settings, startFilters, 0, locks);
            foreach (var seed in seeds)
            {
                var individual = new Individual(population.TakeId(), seed.Document, Array.Empty<int>(), new[] { "seed " + seed.Name }, 0);
                // Two seeds may be the same graph: the user chose them.
                if (round.CopyOf(individual.Fingerprint) == null) round.Know(individual.Fingerprint, "seed " + individual);
                population.Add(individual);
            }
            var seedMembers = population.Members.ToList();
            if (population.Members.Count < settings.PopulationSize) Breeder.RequireUnlockedBlock(seedMembers, locks, "vary the seeds");
            // A variant identical to its seed, or to any member, would be a wasted place: at least one mutation, and no copies.
            var mutator = MutatorFor(settings);
            int attempts = Breeder.AttemptsPerOffspring * (settings.PopulationSize - seedMembers.Count);
            for (int i = 0; population.Members.Count < settings.PopulationSize; i++)
            {
                var parent = seedMembers[i % seedMembers.Count];
                if (attempts-- == 0)
                {
                    foreach (var variant in round.TakeSpares(settings.PopulationSize - population.Members.Count)) population.Add(variant);
                    if (population.Members.Count < settings.PopulationSize)
                        throw round.OnlyCopies(seedMembers.Count == 1 ? $"the seed {seedMembers[0]}" : "the seeds");
                    break;
                }
                var (child, lines) = mutator.Mutate(parent.View.Document, Math.Max(1, settings.MutationsPerOffspring), settings.Strength, random, locks);
                string what = $"variant of {parent}";
                if (round.Try(new Offspring(child, new[] { parent.Id }, new[] { what }.Concat(lines)), what) is Individual accepted) population.Add(accepted);
            }
            return (population, Outcome(population, round.Discarded));
        }

        /// <inheritdoc />
        public StepOutcome Breed(Population population, EvolutionSettings settings, IReadOnlyList<int>? chosen, Random random)
        {
            EvolutionSettings.Require(Problems(settings), "cannot breed");
            if (population.Members.Count < 2) throw new EvolutionException("cannot breed: the population has fewer than two individuals");
            jitter.Scale = JitterStep.Of(population.Records);
            return BreederFor(population, settings, ReplacementRules.For(settings.Steady.Replacement), screened: true)
                .Step(population, settings, settings.Steady.OffspringPerStep, chosen, new BlockLocks(settings.Steady.Locks), random);
        }

        /// <summary>
        /// "More like this": every new tile of the step is member <paramref name="liked"/> cloned and mutated at the settings'
        /// strength (at least one mutation, so none is a copy), through the same copy, validity and look checks as any
        /// step's offspring; as many as <see cref="SteadyOptions.LikeOffspring"/> asks (default: the population size − 2),
        /// fewer when fewer members may leave. The liked member and saved elites never leave.
        /// </summary>
        public StepOutcome BreedLike(Population population, EvolutionSettings settings, int liked, Random random)
        {
            EvolutionSettings.Require(Problems(settings), "cannot breed more like this");
            var parent = population.Chosen(liked);
            var keep = new HashSet<int> { parent.Id };
            int room = settings.Steady.Replacement == ReplacementRule.Worst ? WorstReplacement.Removable(population.Members, keep)
                : population.Members.Count(m => !m.Saved && !keep.Contains(m.Id));
            int count = Math.Min(settings.Steady.LikeOffspring ?? settings.PopulationSize - 2, room);
            if (count < 1)
                throw new EvolutionException($"cannot breed more like {parent}: no other member may leave ({population.Members.Count(m => m.Saved)} are saved elites); save fewer elites");
            var one = settings.Clone();
            one.MutationsPerOffspring = Math.Max(1, one.MutationsPerOffspring);
            jitter.Scale = JitterStep.Of(population.Records);
            var breeder = new Breeder(new OneParentSelection(), crossover, MutatorFor(one), ReplacementRules.For(one.Steady.Replacement), stepFilters);
            var outcome = breeder.Step(population, one, count, new[] { parent.Id }, new BlockLocks(one.Steady.Locks), random);
            return new StepOutcome(outcome.Step, outcome.Parents, true, outcome.Added, outcome.Removed, outcome.Discarded, liked: true);
        }

        /// <inheritdoc />
        public StepOutcome ReplaceBroken(Population population, EvolutionSettings settings, int id, Random random)
        {
            var broken = population.Chosen(id);
            var parents = broken.Parents.Count == 2 && broken.Parents.All(p => population.Member(p) != null) ? broken.Parents : null;
            var one = settings.Clone();
            one.Steady.OffspringPerStep = 1;
            EvolutionSettings.Require(Problems(one), "cannot breed");
            if (population.Members.Count < 2) throw new EvolutionException("cannot breed: the population has fewer than two individuals");
            jitter.Scale = JitterStep.Of(population.Records);
            return BreederFor(population, one, new ChosenReplacement(id), id).Step(population, one, 1, parents, new BlockLocks(one.Steady.Locks), random);
        }

        /// <inheritdoc />
        public IMutator Mutator(EvolutionSettings settings) => MutatorFor(settings);

        /// <summary>
        /// The steady state's breeder; its tournaments never pick member <paramref name="replaced"/> when one is given (a broken
        /// member is no parent of its replacement), and its offspring pass the screen when <paramref name="screened"/> and the settings' screen is on.
        /// </summary>
        private Breeder BreederFor(Population population, EvolutionSettings settings, IReplacement replacement, int? replaced = null, bool screened = false)
        {
            ISelection selection = new TournamentSelection(Math.Min(settings.Steady.TournamentSize, population.Members.Count));
            if (replaced is int id) selection = new ExcludingSelection(selection, id);
            return new Breeder(selection, crossover, MutatorFor(settings), replacement, stepFilters, null, screened && settings.Steady.Screen != null ? screen : null);
        }

        private (Population, StepOutcome) StartRandom(Population population, EvolutionSettings settings, Random random)
        {
            var graphs = new RandomGraphs(catalog);
            string kind = $"random {(settings.Shading == ShadingModel.Lit ? "lit" : "unlit")} {RenderPipelineNames.Display(settings.Pipeline)} graph";
            var round = new BreedingRound(population, settings, randomFilters, 0, new BlockLocks(settings.Steady.Locks));
            int budget = Breeder.AttemptsPerOffspring * settings.PopulationSize;
            while (population.Members.Count < settings.PopulationSize)
            {
                if (budget-- == 0) throw round.OnlyCopies("random graphs");
                var graph = graphs.Create(settings.Shading, "Random.shadergraph", random, settings.Pipeline);
                if (round.Try(new Offspring(graph, Array.Empty<int>(), new[] { kind }), $"random graph {population.Members.Count + 1}") is Individual individual)
                    population.Add(individual);
            }
            return (population, Outcome(population, round.Discarded));
        }

        private static StepOutcome Outcome(Population population, IReadOnlyList<DiscardedAttempt> discarded) =>
            new StepOutcome(0, Array.Empty<int>(), false, population.Members.Select(m => m.Id).ToList(), Array.Empty<int>(), discarded);

        /// <summary>
        /// The mutator for the settings' expansion probability and mix, made once per both (its tables are not small); with
        /// <see cref="SteadyOptions.JitterConstants"/> the mix ends with the jitter, whose scale is set before each step.
        /// </summary>
        private Mutator MutatorFor(EvolutionSettings settings)
        {
            double expansion = settings.Expansion ? settings.ExpansionProbability : 0;
            bool jitters = settings.Steady.JitterConstants;
            if (cachedMutator == null || mutatorExpansion != expansion || mutatorJitters != jitters)
            {
                var mutations = StandardMutations.Create(catalog, expansion);
                cachedMutator = new Mutator(jitters ? mutations.Concat(new IMutation[] { jitter }).ToList() : mutations, catalog);
                mutatorExpansion = expansion;
                mutatorJitters = jitters;
            }
            return cachedMutator;
        }
    }
}
