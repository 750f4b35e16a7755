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
    /// The original tool's algorithm (anchors §1.3), re-implemented as a baseline: generational, the whole
    /// population replaced at every generation by children of the members the user marked
    /// (<see cref="MarkSelection"/>). None marked: a fresh population (<see cref="BlankGraphs"/>, then
    /// mutated); one: clones; two: crossover children (<see cref="BlockPointCrossover"/>, a cut each); more:
    /// crossover children of a random distinct pair of them each. A child of parents is then mutated once when
    /// its expansion draw allows it, a blank graph <see cref="EvolutionSettings.MutationsPerOffspring"/> times,
    /// and the constants the baseline's own operators introduced are re-drawn from their ranges
    /// (<see cref="BaselineMutator"/>, <see cref="ConstantGenes"/>); a seed's never move. No fitness,
    /// tournament, elitism or copy check. Every draw comes from the one generator given.
    /// </summary>
    public sealed class BaselineScheme : IBreedingScheme
    {
        private readonly NodeCatalog catalog;
        private readonly BlockPointCrossover crossover;
        private readonly SteadyScheme replacements;
        private readonly Func<IReadOnlyList<GraphDocument>> library;

        /// <summary>
        /// The baseline with <paramref name="catalog"/>'s nodes, grafting from <paramref name="library"/> (the
        /// original's reference graphs: the session's seeds); a broken member is replaced as <paramref name="replacements"/> does.
        /// </summary>
        public BaselineScheme(NodeCatalog catalog, SteadyScheme replacements, Func<IReadOnlyList<GraphDocument>> library)
        {
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            this.replacements = replacements ?? throw new ArgumentNullException(nameof(replacements));
            this.library = library ?? throw new ArgumentNullException(nameof(library));
            crossover = new BlockPointCrossover(catalog);
        }

        /// <inheritdoc />
        public SessionMode Mode => SessionMode.Baseline;

        /// <inheritdoc />
        public ParentChoice ParentChoice => ParentChoice.AnyNumber;

        /// <inheritdoc />
        public bool TakesDownVotes => false;

        /// <inheritdoc />
        public bool KeepsRanges => true;

        /// <inheritdoc />
        public IReadOnlyList<string> Problems(EvolutionSettings settings)
        {
            var problems = settings.Problems().ToList();
            if (settings.Start == StartMode.Random) problems.Add("the baseline mode starts from seed graphs, not at random");
            if (settings.Steady.Locks.Count > 0) problems.Add("the baseline mode has no block locks (the original tool had none)");
            if (settings.Steady.JitterConstants) problems.Add("the baseline mode has no constant jitter (the original tool's mutations are its own)");
            return problems;
        }

        /// <summary>
        /// The first generation: the seeds unchanged, then clones of them in turn, each mutated as a marked
        /// member's child is (as if the user had marked each), up to the population size. The original never read its seed field; this is how it is wired here.
        /// </summary>
        public (Population Population, StepOutcome Outcome) Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random)
        {
            EvolutionSettings.Require(Problems(settings), "cannot start");
            if (seeds.Count == 0) throw new EvolutionException("cannot start the baseline: it needs at least one seed graph");
            if (seeds.Count > settings.PopulationSize) throw new EvolutionException($"cannot start: {seeds.Count} seeds do not fit in a population of {settings.PopulationSize}");
            var population = new Population();
            foreach (var seed in seeds)
                population.Add(new Individual(population.TakeId(), seed.Document, Array.Empty<int>(), new[] { "seed " + seed.Name }, 0) { Genes = ConstantGenes.None() });
            var seedMembers = population.Members.ToList();
            var mutator = MutatorFor(settings, seeds.Select(s => s.Document).ToList());
            for (int i = 0; population.Members.Count < settings.PopulationSize; i++)
            {
                var clone = Offspring.CloneOf(seedMembers[i % seedMembers.Count].AsParent(), random);
                mutator.Mutate(clone, settings.MutationsPerOffspring, settings.Strength, random, BlockLocks.None);
                population.Add(new Individual(population.TakeId(), clone.Graph, clone.Parents, clone.Operations, 0) { Genes = clone.Genes });
            }
            return (population, new StepOutcome(0, Array.Empty<int>(), false, population.Members.Select(m => m.Id).ToList(), Array.Empty<int>()));
        }

        /// <summary>
        /// The next generation: the marked members are <paramref name="chosen"/> (any number of member ids) or else
        /// those with a positive score, and their children replace every member, saved ones included.
        /// </summary>
        public StepOutcome Breed(Population population, EvolutionSettings settings, IReadOnlyList<int>? chosen, Random random)
        {
            EvolutionSettings.Require(Problems(settings), "cannot breed");
            var breeder = new Breeder(new MarkSelection(), crossover, MutatorFor(settings, library()), new GenerationalReplacement(),
                Array.Empty<IOffspringFilter>(), new BlankGraphs(settings.Pipeline));
            return breeder.Step(population, settings, population.Members.Count, chosen, BlockLocks.None, random);
        }

        /// <summary>
        /// As the steady state replaces it (the original tool had no such step); the new member, bred by
        /// ShaderEvo's operators from members, has no constant ranges, as a seed (<see cref="ConstantGenes.None"/>).
        /// </summary>
        public StepOutcome ReplaceBroken(Population population, EvolutionSettings settings, int id, Random random)
        {
            var outcome = replacements.ReplaceBroken(population, settings, id, random);
            foreach (var added in outcome.Added)
            {
                var member = population.Member(added)!;
                member.Genes = ConstantGenes.None();
            }
            return outcome;
        }

        /// <inheritdoc />
        public IMutator Mutator(EvolutionSettings settings) => MutatorFor(settings, library());

        private BaselineMutator MutatorFor(EvolutionSettings settings, IReadOnlyList<GraphDocument> grafts) =>
            new BaselineMutator(catalog, grafts, settings.Expansion, settings.ExpansionProbability);
    }
}
