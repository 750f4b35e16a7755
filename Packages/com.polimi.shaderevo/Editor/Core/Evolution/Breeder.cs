#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// One step of breeding, composed of parts as GeneticSharp's <c>GeneticAlgorithm</c> is: the
    /// <see cref="ISelection"/> picks the parents, the <see cref="IReplacement"/> who leaves (first, so a
    /// step that cannot make room changes nothing), the <see cref="ICrossover"/> makes children of two
    /// parents (one parent: a clone; none: a blank graph), the <see cref="IMutator"/> mutates each, and
    /// the offspring filters, in order, turn down the ones that would waste a tile: each is bred again,
    /// up to <see cref="AttemptsPerOffspring"/> times, and when the attempts run out the filters' near
    /// misses stand in. With an <see cref="IOffspringScreen"/> that takes the step, each offspring wanted is several
    /// candidates through the filters, and the screen chooses which are shown. Every draw comes from the one random generator given.
    /// </summary>
    public sealed class Breeder
    {
        /// <summary>How many attempts may be discarded per offspring wanted before the step gives up with an error.</summary>
        public const int AttemptsPerOffspring = 16;

        private readonly ISelection selection;
        private readonly ICrossover crossover;
        private readonly IMutator mutator;
        private readonly IReplacement replacement;
        private readonly IReadOnlyList<IOffspringFilter> filters;
        private readonly BlankGraphs? blank;
        private readonly IOffspringScreen? screen;

        /// <summary>
        /// A breeder of these parts; <paramref name="blank"/> makes the offspring of a step with no parents (none: such a step is an error),
        /// and <paramref name="screen"/>, when given, chooses each step's offspring among several candidates each.
        /// </summary>
        public Breeder(ISelection selection, ICrossover crossover, IMutator mutator, IReplacement replacement, IReadOnlyList<IOffspringFilter> filters, BlankGraphs? blank = null,
            IOffspringScreen? screen = null)
        {
            this.screen = screen;
            this.selection = selection ?? throw new ArgumentNullException(nameof(selection));
            this.crossover = crossover ?? throw new ArgumentNullException(nameof(crossover));
            this.mutator = mutator ?? throw new ArgumentNullException(nameof(mutator));
            this.replacement = replacement ?? throw new ArgumentNullException(nameof(replacement));
            this.filters = filters ?? throw new ArgumentNullException(nameof(filters));
            this.blank = blank;
        }

        /// <summary>
        /// Breeds <paramref name="count"/> offspring into <paramref name="population"/> with <paramref name="settings"/>:
        /// the parents are <paramref name="chosen"/> (member ids, as the selection takes them) or the selection's own,
        /// and nothing feeding a block of <paramref name="locks"/> changes.
        /// </summary>
        /// <exception cref="EvolutionException">
        /// The chosen parents do not suit the selection, there is no room, every block is locked, or only copies could be bred.
        /// </exception>
        public StepOutcome Step(Population population, EvolutionSettings settings, int count, IReadOnlyList<int>? chosen, BlockLocks locks, Random random)
        {
            var (parents, byUser) = selection.Select(population, chosen, random);
            if (parents.Count > 0) RequireUnlockedBlock(parents, locks, "breed");
            var removed = replacement.ChooseRemoved(population.Members, new HashSet<int>(parents.Select(p => p.Id)), count, random);

            var round = new BreedingRound(population, settings, filters, population.Step + 1, locks);
            round.KnowWhenAsked(population.Members.Select(m => (m, (parents.Contains(m) ? "parent " : "member ") + m)).ToList());
            int breadth = screen?.Breadth(population, settings, byUser ? parents.Select(p => p.Id).ToList() : (IReadOnlyList<int>)Array.Empty<int>()) ?? 1;
            var offspring = breadth > 1 ? Screened(round, parents, count, breadth, settings, locks, random) : Bred(round, parents, count, settings, locks, random);
            for (int i = 0; i < offspring.Count; i++) population.Replace(removed[i], offspring[i]);
            foreach (var gone in removed) gone.Document = null;
            population.Step = round.Step;
            return new StepOutcome(round.Step, parents.Select(p => p.Id).ToList(), byUser, offspring.Select(o => o.Id).ToList(), removed.Select(r => r.Id).ToList(), round.Discarded);
        }

        /// <summary>The step's <paramref name="count"/> offspring, each the first attempt the filters let through.</summary>
        private List<Individual> Bred(BreedingRound round, IReadOnlyList<Individual> parents, int count, EvolutionSettings settings, BlockLocks locks, Random random)
        {
            var offspring = new List<Individual>();
            int budget = AttemptsPerOffspring * count;
            while (offspring.Count < count)
                foreach (var child in Children(parents, random, locks))
                {
                    if (offspring.Count == count) break;
                    if (budget-- == 0)
                    {
                        // Out of attempts: the filters' near misses stand in, else the step fails.
                        offspring.AddRange(round.TakeSpares(count - offspring.Count));
                        if (offspring.Count < count) throw round.OnlyCopies(string.Join(" and ", parents));
                        break;
                    }
                    mutator.Mutate(child, settings.MutationsPerOffspring, settings.Strength, random, locks);
                    if (round.Try(child, Name("offspring", offspring.Count + 1, child)) is Individual individual) offspring.Add(individual);
                }
            return offspring;
        }

        /// <summary>
        /// The step's <paramref name="count"/> offspring as the screen chooses them among <paramref name="breadth"/> candidates
        /// per offspring, each through the filters (as many attempts per candidate as unscreened per offspring); when the
        /// attempts run out, the screen chooses among those there are, and near misses stand in for the rest.
        /// </summary>
        private List<Individual> Screened(BreedingRound round, IReadOnlyList<Individual> parents, int count, int breadth, EvolutionSettings settings, BlockLocks locks, Random random)
        {
            var candidates = new List<Candidate>();
            int wanted = count * breadth;
            int budget = AttemptsPerOffspring * wanted;
            while (candidates.Count < wanted && budget > 0)
                foreach (var child in Children(parents, random, locks))
                {
                    if (candidates.Count == wanted || budget-- == 0) break;
                    mutator.Mutate(child, settings.MutationsPerOffspring, settings.Strength, random, locks);
                    if (round.Consider(child, Name("candidate", candidates.Count + 1, child)) is Candidate candidate) candidates.Add(candidate);
                }
            var offspring = screen!.Choose(candidates, count, round).Select(c => round.Accept(c.Candidate, c.Why)).ToList();
            if (offspring.Count < count) offspring.AddRange(round.TakeSpares(count - offspring.Count));
            if (offspring.Count < count) throw round.OnlyCopies(string.Join(" and ", parents));
            return offspring;
        }

        private static string Name(string what, int number, Offspring child) => child.Parents.Count == 0 ? $"{what} {number}" : $"{what} {number} of #{child.Parents[0]}";

        /// <summary>
        /// The next children, made as they are taken: of no parent, a blank graph; of one, a clone; of two, the
        /// crossover's; of more, the crossover's of a pair drawn anew for each crossover (the original's rule).
        /// </summary>
        private IEnumerable<Offspring> Children(IReadOnlyList<Individual> parents, Random random, BlockLocks locks)
        {
            if (parents.Count == 0)
            {
                yield return (blank ?? throw new EvolutionException("cannot breed: no parents were selected")).Make(random);
                yield break;
            }
            if (parents.Count == 1)
            {
                yield return Offspring.CloneOf(parents[0].AsParent(), random);
                yield break;
            }
            int i = 0, j = 1;
            if (parents.Count > 2)
            {
                i = random.Next(parents.Count);
                j = random.Next(parents.Count - 1);
                if (j >= i) j++;
            }
            foreach (var child in crossover.Cross(parents[i].AsParent(), parents[j].AsParent(), random, locks)) yield return child;
        }

        /// <summary>Throws unless one of <paramref name="parents"/> has a block <paramref name="locks"/> leave open to change.</summary>
        /// <exception cref="EvolutionException">Every block of every parent is locked.</exception>
        public static void RequireUnlockedBlock(IEnumerable<Individual> parents, BlockLocks locks, string action)
        {
            foreach (var parent in parents)
                if (parent.Document!.OutputBlocks.Any(b => !locks.IsLocked(b))) return;
            throw new EvolutionException($"cannot {action}: every block is locked ({string.Join(", ", locks.Names)}), so nothing can change; unlock a block");
        }
    }
}
