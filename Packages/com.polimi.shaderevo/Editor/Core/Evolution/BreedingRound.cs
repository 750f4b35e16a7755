#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// One round of breeding (a step, or the first population): the graphs known so far and how the log
    /// names them, the offspring accepted, the attempts the filters discarded and why, and the near misses
    /// kept in case nothing better comes.
    /// </summary>
    public sealed class BreedingRound
    {
        private readonly Population population;
        private readonly IReadOnlyList<IOffspringFilter> filters;
        private readonly Dictionary<string, string> known = new Dictionary<string, string>(StringComparer.Ordinal);
        private IEnumerable<(Individual Member, string Label)>? members;
        private readonly List<Individual> accepted = new List<Individual>();
        private readonly List<(Candidate Candidate, double Score)> spares = new List<(Candidate, double)>();
        private readonly List<DiscardedAttempt> discarded = new List<DiscardedAttempt>();
        private readonly BlockLocks locks;

        /// <summary>A round breeding into <paramref name="population"/> for step <paramref name="step"/> (0: the first population), with <paramref name="locks"/>.</summary>
        public BreedingRound(Population population, EvolutionSettings settings, IReadOnlyList<IOffspringFilter> filters, int step, BlockLocks locks)
        {
            this.locks = locks;
            this.population = population;
            this.filters = filters;
            Settings = settings;
            Step = step;
        }

        /// <summary>The settings the round breeds with.</summary>
        public EvolutionSettings Settings { get; }

        /// <summary>The step the offspring are born in.</summary>
        public int Step { get; }

        /// <summary>The attempts discarded, in order, and why.</summary>
        public IReadOnlyList<DiscardedAttempt> Discarded => discarded;

        /// <summary>The members and the offspring accepted so far: what a new offspring is compared with.</summary>
        public IEnumerable<Individual> Others => population.Members.Concat(accepted.Where(a => population.Member(a.Id) == null));

        /// <summary>Registers a graph the offspring must not copy, named <paramref name="label"/> in the log (<c>parent #3</c>).</summary>
        public void Know(string fingerprint, string label) => Known[fingerprint] = label;

        /// <summary>
        /// Registers the graphs of <paramref name="named"/> (members and how the log names them) as <see cref="Know"/> does,
        /// when a filter first asks: their fingerprints cost a pass over each graph, which a round without a copy check never needs.
        /// </summary>
        public void KnowWhenAsked(IEnumerable<(Individual Member, string Label)> named) => members = named;

        /// <summary>The name of the known graph with <paramref name="fingerprint"/>, or null.</summary>
        public string? CopyOf(string fingerprint) => Known.TryGetValue(fingerprint, out var label) ? label : null;

        private Dictionary<string, string> Known
        {
            get
            {
                if (members != null)
                {
                    var named = members;
                    members = null;
                    foreach (var (member, label) in named) known[member.Fingerprint] = label;
                }
                return known;
            }
        }

        /// <summary>
        /// Runs the filters on <paramref name="offspring"/> (<paramref name="what"/> names it in the log): when it
        /// passes, it becomes an individual of this round's step, with the next id, known from now on; else null.
        /// </summary>
        public Individual? Try(Offspring offspring, string what)
        {
            var candidate = new Candidate(offspring);
            return Passes(candidate, what) ? Accept(candidate, offspring.Operations) : null;
        }

        /// <summary>
        /// Runs the filters on <paramref name="offspring"/> as <see cref="Try"/> does, but keeps one that passes as a
        /// candidate (no id, not yet among <see cref="Others"/>) for a screen to choose from: named <paramref name="what"/>,
        /// it is known from now on, so no later candidate copies it. Null when a filter turned it down.
        /// </summary>
        public Candidate? Consider(Offspring offspring, string what)
        {
            var candidate = new Candidate(offspring);
            if (!Passes(candidate, what)) return null;
            Known[candidate.Fingerprint] = what;
            return candidate;
        }

        /// <summary>Makes <paramref name="candidate"/> (from <see cref="Consider"/>) an individual of this round's step, its operations followed by <paramref name="note"/>.</summary>
        public Individual Accept(Candidate candidate, string note) => Accept(candidate, candidate.Offspring.Operations.Concat(new[] { note }).ToList());

        /// <summary>Whether <paramref name="candidate"/> (<paramref name="what"/> in the log) passes every filter; the first that turns it down logs why and may keep it as a near miss.</summary>
        private bool Passes(Candidate candidate, string what)
        {
            foreach (var filter in filters)
            {
                var verdict = filter.Judge(candidate, this);
                if (verdict.Passed) continue;
                discarded.Add(new DiscardedAttempt(what, verdict.Reason!.Value, verdict.Detail!));
                if (verdict.SpareScore is double score) spares.Add((candidate, score));
                return false;
            }
            return true;
        }

        /// <summary>
        /// Up to <paramref name="count"/> individuals from the near misses, best first (different pictures before
        /// wasted ones, the farthest from the rest first), each still a new graph: for when the attempts run out.
        /// </summary>
        public IReadOnlyList<Individual> TakeSpares(int count)
        {
            var taken = new List<Individual>();
            foreach (var (candidate, score) in spares.OrderByDescending(s => s.Score))
            {
                if (taken.Count == count) break;
                if (Known.ContainsKey(candidate.Fingerprint)) continue;
                string why = score < 0 ? "its preview is wasted" : $"nearest preview at {score.ToString("0.####", CultureInfo.InvariantCulture)}";
                taken.Add(Accept(candidate, candidate.Offspring.Operations.Concat(new[] { $"kept for want of a better one: the most different of its step's attempts ({why})" }).ToList()));
            }
            return taken;
        }

        /// <summary>The error when the attempts from <paramref name="parents"/> ran out with too few new graphs.</summary>
        public EvolutionException OnlyCopies(string parents)
        {
            string locked = locks.Names.Count == 0 ? "" : $" with {string.Join(", ", locks.Names)} locked";
            string expansion = Settings.Expansion ? "" : ", turn graph expansion on";
            return new EvolutionException(
                $"cannot breed a new graph: {discarded.Count} attempts from {parents} all gave copies of the parents, their siblings or members "
                + $"({string.Join("; ", discarded.Distinct().Take(3))}); there is too little to change at {StrengthPolicy.Name(Settings.Strength)} strength{locked}. "
                + $"Raise the strength{(locks.Names.Count == 0 ? "" : ", unlock blocks")}{expansion} or add mutations per offspring");
        }

        private Individual Accept(Candidate candidate, IReadOnlyList<string> operations)
        {
            var offspring = candidate.Offspring;
            var individual = new Individual(population.TakeId(), offspring.Graph, offspring.Parents, operations, Step) { Genes = offspring.Genes };
            // Filters that computed the fingerprints leave them to the individual; without filters nothing needs them yet.
            if (candidate.Known is GraphFingerprint view)
            {
                individual.View = view;
                Known[view.Graph] = (Step == 0 ? "member " : "sibling ") + individual;
            }
            accepted.Add(individual);
            return individual;
        }
    }
}
