#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// One steady-state step: two parents (the user's, or by tournament), crossover and mutation make
    /// the offspring, which take the places of individuals removed at random among those neither
    /// saved, nor parents of this step, nor new. An offspring that computes the same as a parent, a
    /// sibling or any member (<see cref="GraphFingerprint"/>) would waste a tile: it is discarded and
    /// bred again, up to <see cref="AttemptsPerOffspring"/> times. With a <see cref="PreviewJudge"/>, so
    /// is one whose preview shows nothing or one flat colour, or looks like theirs; when the attempts run
    /// out, the most different of those stand in. Every draw comes from the one random generator given.
    /// </summary>
    public sealed class Breeder
    {
        /// <summary>How many copies may be discarded per offspring wanted before the step gives up with an error.</summary>
        public const int AttemptsPerOffspring = 16;

        private readonly NodeCatalog catalog;
        private readonly SubtreeCrossover crossover;
        private readonly GraphValidator validator;
        private readonly IReplacement replacement;
        private readonly PreviewJudge? judge;
        private Mutator? cachedMutator;
        private double mutatorExpansion;

        /// <summary>
        /// A breeder using <paramref name="catalog"/>'s nodes and <paramref name="replacement"/> (random by
        /// default); with a <paramref name="judge"/>, offspring whose previews would waste a tile are bred again.
        /// </summary>
        public Breeder(NodeCatalog catalog, IReplacement? replacement = null, PreviewJudge? judge = null)
        {
            this.judge = judge;
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            // Operators build valid graphs; each offspring is validated once, after all of them.
            crossover = new SubtreeCrossover(catalog, validates: false);
            validator = new GraphValidator(catalog);
            this.replacement = replacement ?? new RandomReplacement();
        }

        /// <summary>
        /// Breeds one step into <paramref name="population"/> with <paramref name="settings"/>; parents
        /// are <paramref name="chosenParents"/> (two distinct members) or, when null, picked by tournament.
        /// </summary>
        /// <exception cref="EvolutionException">
        /// The parents are not two distinct members, there is no room, every block is locked, or only copies could be bred.
        /// </exception>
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
            var locks = new BlockLocks(settings.Locks);
            RequireUnlockedBlock(parents, locks, "breed");

            // Choose who leaves first, so a step that cannot make room changes nothing.
            var keep = new HashSet<int>(parents.Select(p => p.Id));
            var removed = replacement.ChooseRemoved(population.Members, keep, settings.OffspringPerStep, random);

            int step = population.Step + 1;
            var taken = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (var member in population.Members) taken[member.Fingerprint] = (keep.Contains(member.Id) ? "parent " : "member ") + member;
            var offspring = new List<Individual>();
            var discarded = new List<string>();
            var spare = new List<Candidate>();
            var mutator = settings.MutationsPerOffspring > 0 ? MutatorFor(settings) : null;
            int budget = AttemptsPerOffspring * settings.OffspringPerStep;
            while (offspring.Count < settings.OffspringPerStep)
            {
                var (first, second, exchanged) = crossover.Cross(parents[0].View, parents[1].View, random, locks);
                foreach (var (child, own, other) in new[] { (first, parents[0], parents[1]), (second, parents[1], parents[0]) })
                {
                    if (offspring.Count == settings.OffspringPerStep) break;
                    if (budget-- == 0)
                    {
                        // Out of attempts: the most different pictures found stand in, else the step fails.
                        TakeSpares(spare, offspring, settings.OffspringPerStep, taken, population, step);
                        if (offspring.Count < settings.OffspringPerStep) throw OnlyCopies(discarded, $"{parents[0]} and {parents[1]}", settings);
                        break;
                    }
                    var operations = new List<string>
                    {
                        exchanged.Count == 0 ? $"crossover of {own} with {other}: no subtree could be exchanged" : $"crossover of {own} with {other} (keeps {own}'s target)",
                    };
                    operations.AddRange(exchanged);
                    var document = child;
                    if (mutator != null)
                    {
                        // The crossover child is this step's own working copy: mutated as it is, not copied again.
                        var (mutated, lines) = mutator.MutateOwned(child, settings.MutationsPerOffspring, settings.Strength, random, locks, validateEach: false);
                        document = mutated;
                        operations.AddRange(lines);
                    }
                    string what = $"offspring {offspring.Count + 1} of {own}";
                    if (Discard(taken, document, what, discarded, out var view) || Invalid(document, what, discarded)) continue;
                    string print = view.Graph;
                    if (Looks(document, print, population.Members.Concat(offspring), settings, what, discarded) is double nearest)
                    {
                        spare.Add(new Candidate(document, view, new[] { own.Id, other.Id }, operations, nearest));
                        continue;
                    }
                    var individual = new Individual(population.TakeId(), document, new[] { own.Id, other.Id }, operations, step) { View = view };
                    taken[print] = "sibling " + individual;
                    offspring.Add(individual);
                }
            }
            for (int i = 0; i < offspring.Count; i++) population.Replace(removed[i], offspring[i]);
            foreach (var gone in removed) gone.Document = null;
            population.Step = step;
            return new StepOutcome(step, parents.Select(p => p.Id).ToList(), chosenParents != null, offspring.Select(o => o.Id).ToList(), removed.Select(r => r.Id).ToList(), discarded);
        }

        /// <summary>
        /// The first population: each seed unchanged, then mutated variants of the seeds in turn until
        /// <see cref="EvolutionSettings.PopulationSize"/>, each different from every member before it;
        /// or, for a random start, distinct random graphs. The outcome is step 0, with its discarded attempts.
        /// </summary>
        /// <param name="settings">Population size, start mode, mutation settings and locks.</param>
        /// <param name="seeds">The seed graphs (multi-JSON: upgrade legacy seeds first) with the names to record.</param>
        /// <param name="random">The session's random generator.</param>
        /// <exception cref="EvolutionException">Bad settings or seeds, every block locked, or only copies could be bred.</exception>
        public (Population Population, StepOutcome Outcome) Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random)
        {
            var problems = settings.Problems();
            if (problems.Count > 0) throw new EvolutionException("cannot start: " + string.Join("; ", problems));
            var population = new Population();
            var taken = new Dictionary<string, string>(StringComparer.Ordinal);
            var discarded = new List<string>();
            if (settings.Start == StartMode.Random)
            {
                var graphs = new RandomGraphs(catalog);
                string kind = $"random {(settings.Lit ? "lit" : "unlit")} {RenderPipelineNames.Display(settings.Pipeline)} graph";
                int budget = AttemptsPerOffspring * settings.PopulationSize;
                while (population.Members.Count < settings.PopulationSize)
                {
                    if (budget-- == 0) throw OnlyCopies(discarded, "random graphs", settings);
                    var graph = graphs.Create(settings.Lit, "Random.shadergraph", random, settings.Pipeline);
                    if (Discard(taken, graph, $"random graph {population.Members.Count + 1}", discarded, out var randomView)) continue;
                    var individual = new Individual(population.TakeId(), graph, Array.Empty<int>(), new[] { kind }, 0) { View = randomView };
                    taken[individual.Fingerprint] = "member " + individual;
                    population.Add(individual);
                }
                return (population, Outcome(population, discarded));
            }
            if (seeds.Count == 0) throw new EvolutionException("cannot start: a seeded start needs at least one seed graph");
            if (seeds.Count > settings.PopulationSize)
                throw new EvolutionException($"cannot start: {seeds.Count} seeds do not fit in a population of {settings.PopulationSize}");
            foreach (var seed in seeds)
            {
                var individual = new Individual(population.TakeId(), seed.Document, Array.Empty<int>(), new[] { "seed " + seed.Name }, 0);
                // Two seeds may be the same graph: the user chose them.
                if (!taken.ContainsKey(individual.Fingerprint)) taken[individual.Fingerprint] = "seed " + individual;
                population.Add(individual);
            }
            var seedMembers = population.Members.ToList();
            var locks = new BlockLocks(settings.Locks);
            if (population.Members.Count < settings.PopulationSize) RequireUnlockedBlock(seedMembers, locks, "vary the seeds");
            // A variant identical to its seed, or to any member, would be a wasted place: at least one mutation, and no copies.
            var mutator = MutatorFor(settings);
            var spare = new List<Candidate>();
            int attempts = AttemptsPerOffspring * (settings.PopulationSize - seedMembers.Count);
            for (int i = 0; population.Members.Count < settings.PopulationSize; i++)
            {
                var parent = seedMembers[i % seedMembers.Count];
                if (attempts-- == 0)
                {
                    var variants = new List<Individual>();
                    TakeSpares(spare, variants, settings.PopulationSize - population.Members.Count, taken, population, 0);
                    foreach (var variant in variants) population.Add(variant);
                    if (population.Members.Count < settings.PopulationSize)
                        throw OnlyCopies(discarded, seedMembers.Count == 1 ? $"the seed {seedMembers[0]}" : "the seeds", settings);
                    break;
                }
                var (child, lines) = mutator.Mutate(parent.View.Document, Math.Max(1, settings.MutationsPerOffspring), settings.Strength, random, locks);
                string what = $"variant of {parent}";
                if (Discard(taken, child, what, discarded, out var view)) continue;
                var operations = new List<string> { what };
                operations.AddRange(lines);
                if (Looks(child, view.Graph, population.Members, settings, what, discarded) is double nearest)
                {
                    spare.Add(new Candidate(child, view, new[] { parent.Id }, operations, nearest));
                    continue;
                }
                var individual = new Individual(population.TakeId(), child, new[] { parent.Id }, operations, 0) { View = view };
                taken[view.Graph] = "member " + individual;
                population.Add(individual);
            }
            return (population, Outcome(population, discarded));
        }

        private static StepOutcome Outcome(Population population, List<string> discarded) =>
            new StepOutcome(0, Array.Empty<int>(), false, population.Members.Select(m => m.Id).ToList(), Array.Empty<int>(), discarded);

        /// <summary>
        /// When the preview check is on and <paramref name="graph"/>'s preview is wasted or looks like one
        /// of <paramref name="others"/>': the reason joins <paramref name="discarded"/> and the result is its
        /// score as a spare (its distance to the nearest, −1 when wasted). Null when it may stay.
        /// </summary>
        private double? Looks(GraphDocument graph, string print, IEnumerable<Individual> others, EvolutionSettings settings, string what, List<string> discarded)
        {
            if (judge == null || !settings.LookCheck) return null;
            var (problem, wasted, nearest) = judge.Judge(graph, print, others, settings);
            if (problem == null) return null;
            discarded.Add($"{what}: {problem}");
            return wasted ? -1 : nearest;
        }

        /// <summary>
        /// Fills <paramref name="into"/> up to <paramref name="wanted"/> from the spares, best first (different
        /// pictures before wasted ones, the farthest from the rest first), each still a new graph.
        /// </summary>
        private static void TakeSpares(List<Candidate> spare, List<Individual> into, int wanted, Dictionary<string, string> taken, Population population, int step)
        {
            foreach (var candidate in spare.OrderByDescending(c => c.Score))
            {
                if (into.Count == wanted) return;
                if (taken.ContainsKey(candidate.Print)) continue;
                string why = candidate.Score < 0 ? "its preview is wasted" : $"nearest preview at {candidate.Score.ToString("0.####", System.Globalization.CultureInfo.InvariantCulture)}";
                var operations = candidate.Operations.Concat(new[] { $"kept for want of a better one: the most different of its step's attempts ({why})" }).ToList();
                var individual = new Individual(population.TakeId(), candidate.Document, candidate.Parents, operations, step) { View = candidate.View };
                taken[candidate.Print] = (step == 0 ? "member " : "sibling ") + individual;
                into.Add(individual);
            }
        }

        /// <summary>An offspring the preview check turned down, kept in case nothing better comes.</summary>
        private sealed class Candidate
        {
            public Candidate(GraphDocument document, GraphFingerprint view, IReadOnlyList<int> parents, IReadOnlyList<string> operations, double score)
            {
                Document = document;
                View = view;
                Parents = parents;
                Operations = operations;
                Score = score;
            }

            public GraphDocument Document { get; }

            public GraphFingerprint View { get; }

            public string Print => View.Graph;

            public IReadOnlyList<int> Parents { get; }

            public IReadOnlyList<string> Operations { get; }

            public double Score { get; }
        }

        /// <summary>Whether <paramref name="graph"/> copies a graph in <paramref name="taken"/>; if so, the reason joins <paramref name="discarded"/>.</summary>
        private static bool Discard(Dictionary<string, string> taken, GraphDocument graph, string what, List<string> discarded, out GraphFingerprint view)
        {
            view = new GraphFingerprint(graph);
            if (!taken.TryGetValue(view.Graph, out var copied)) return false;
            discarded.Add($"{what}: a copy of {copied}");
            return true;
        }

        /// <summary>Whether <paramref name="graph"/> has an error; if so, the first joins <paramref name="discarded"/>.</summary>
        private bool Invalid(GraphDocument graph, string what, List<string> discarded)
        {
            var error = validator.Validate(graph).FirstOrDefault(p => p.Severity == DiagnosticSeverity.Error);
            if (error == null) return false;
            discarded.Add($"{what}: not a valid graph ({error})");
            return true;
        }

        private static void RequireUnlockedBlock(IEnumerable<Individual> parents, BlockLocks locks, string action)
        {
            foreach (var parent in parents)
                if (parent.Document!.OutputBlocks.Any(b => !locks.IsLocked(b))) return;
            throw new EvolutionException($"cannot {action}: every block is locked ({string.Join(", ", locks.Names)}), so nothing can change; unlock a block");
        }

        private static EvolutionException OnlyCopies(List<string> discarded, string parents, EvolutionSettings settings)
        {
            string locked = settings.Locks.Count == 0 ? "" : $" with {string.Join(", ", settings.Locks)} locked";
            string expansion = settings.Expansion ? "" : ", turn graph expansion on";
            return new EvolutionException(
                $"cannot breed a new graph: {discarded.Count} attempts from {parents} all gave copies of the parents, their siblings or members "
                + $"({string.Join("; ", discarded.Distinct().Take(3))}); there is too little to change at {StrengthPolicy.Name(settings.Strength)} strength{locked}. "
                + $"Raise the strength{(settings.Locks.Count == 0 ? "" : ", unlock blocks")}{expansion} or add mutations per offspring");
        }

        /// <summary>The mutator for the settings' expansion probability, made once per probability (its tables are not small).</summary>
        private Mutator MutatorFor(EvolutionSettings settings)
        {
            double expansion = settings.Expansion ? settings.ExpansionProbability : 0;
            if (cachedMutator == null || mutatorExpansion != expansion)
            {
                cachedMutator = new Mutator(StandardMutations.Create(catalog, expansion), catalog);
                mutatorExpansion = expansion;
            }
            return cachedMutator;
        }
    }
}
