#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// The benchmark's statistics for two modes run on the same sessions (<see cref="SessionPair"/>). Success is
    /// reaching the target within the seconds budget; a session's user-seconds to the target count at the budget
    /// when it did not. It gives the exact McNemar test on success (two-sided binomial on the pairs where only one
    /// mode succeeded) and the reference's user-seconds over the candidate's, as a ratio of medians and of means
    /// (above 1: the candidate needs fewer), each with a 95% percentile bootstrap interval that resamples projects,
    /// not sessions: a project's targets share its look, so its sessions are not independent. The median ratio
    /// jumps when a success rate crosses one half (a median at the budget), so both are given.
    /// </summary>
    public sealed class PairedComparison
    {
        /// <summary>Bootstrap resamples unless told.</summary>
        public const int DefaultResamples = 2000;

        /// <summary>The seconds-budget of the comparison: a success after it is none.</summary>
        public double SecondsBudget { get; }

        /// <summary>The pairs compared.</summary>
        public int Pairs { get; }

        /// <summary>The projects the pairs come from.</summary>
        public int Projects { get; }

        /// <summary>Pairs where both modes reached the target.</summary>
        public int Both { get; }

        /// <summary>Pairs where only the candidate did.</summary>
        public int OnlyCandidate { get; }

        /// <summary>Pairs where only the reference did.</summary>
        public int OnlyReference { get; }

        /// <summary>Pairs where neither did.</summary>
        public int Neither { get; }

        /// <summary>The exact two-sided McNemar p-value (1 when no pair is discordant).</summary>
        public double McNemarP { get; }

        /// <summary>The reference's median user-seconds to the target over the candidate's.</summary>
        public double MedianRatio { get; }

        /// <summary>The 95% bootstrap interval of <see cref="MedianRatio"/>, projects resampled.</summary>
        public (double Low, double High) MedianRatioInterval { get; }

        /// <summary>The reference's mean user-seconds to the target over the candidate's.</summary>
        public double MeanRatio { get; }

        /// <summary>The 95% bootstrap interval of <see cref="MeanRatio"/>, projects resampled.</summary>
        public (double Low, double High) MeanRatioInterval { get; }

        /// <summary>
        /// Compares <paramref name="pairs"/> (at least one) with <paramref name="secondsBudget"/> as the budget, drawing
        /// <paramref name="resamples"/> bootstrap resamples of the projects from a generator seeded with <paramref name="seed"/>.
        /// </summary>
        public PairedComparison(IReadOnlyList<SessionPair> pairs, double secondsBudget, int resamples = DefaultResamples, int seed = 1)
        {
            if (pairs == null || pairs.Count == 0) throw new ArgumentException("nothing to compare", nameof(pairs));
            if (!(secondsBudget > 0)) throw new ArgumentOutOfRangeException(nameof(secondsBudget), secondsBudget, "the seconds budget must be positive");
            if (resamples < 1) throw new ArgumentOutOfRangeException(nameof(resamples), resamples, "at least one resample");
            SecondsBudget = secondsBudget;
            Pairs = pairs.Count;
            var candidate = pairs.Select(p => Success(p.CandidateReached, p.CandidateSeconds)).ToList();
            var reference = pairs.Select(p => Success(p.ReferenceReached, p.ReferenceSeconds)).ToList();
            for (int i = 0; i < pairs.Count; i++)
            {
                if (candidate[i] && reference[i]) Both++;
                else if (candidate[i]) OnlyCandidate++;
                else if (reference[i]) OnlyReference++;
                else Neither++;
            }
            McNemarP = ExactMcNemar(OnlyCandidate, OnlyReference);

            var projects = pairs.GroupBy(p => p.Project, StringComparer.Ordinal).OrderBy(g => g.Key, StringComparer.Ordinal)
                .Select(g => g.Select(p => (Candidate: ToTarget(p.CandidateReached, p.CandidateSeconds), Reference: ToTarget(p.ReferenceReached, p.ReferenceSeconds))).ToList()).ToList();
            Projects = projects.Count;
            (MedianRatio, MeanRatio) = Ratios(projects);
            var random = new Random(seed);
            var medians = new double[resamples];
            var means = new double[resamples];
            var drawn = new List<List<(double, double)>>(projects.Count);
            for (int r = 0; r < resamples; r++)
            {
                drawn.Clear();
                for (int k = 0; k < projects.Count; k++) drawn.Add(projects[random.Next(projects.Count)]);
                (medians[r], means[r]) = Ratios(drawn);
            }
            MedianRatioInterval = (Quantile(medians, 0.025), Quantile(medians, 0.975));
            MeanRatioInterval = (Quantile(means, 0.025), Quantile(means, 0.975));
        }

        /// <summary>
        /// The exact two-sided McNemar p-value for <paramref name="onlyA"/> and <paramref name="onlyB"/> discordant pairs:
        /// twice the binomial(n, ½) tail at the smaller count, at most 1.
        /// </summary>
        public static double ExactMcNemar(int onlyA, int onlyB)
        {
            if (onlyA < 0 || onlyB < 0) throw new ArgumentOutOfRangeException(nameof(onlyA), "counts are 0 or more");
            int n = onlyA + onlyB, k = Math.Min(onlyA, onlyB);
            if (n == 0) return 1;
            // In logs: C(n, i) / 2^n underflows nothing up to thousands of pairs this way.
            double tail = 0;
            double logHalf = n * Math.Log(0.5);
            for (int i = 0; i <= k; i++) tail += Math.Exp(LogChoose(n, i) + logHalf);
            return Math.Min(1, 2 * tail);
        }

        /// <summary>The q-quantile of <paramref name="values"/>, interpolated between order statistics.</summary>
        public static double Quantile(IReadOnlyList<double> values, double q)
        {
            if (values.Count == 0) return double.NaN;
            var sorted = values.OrderBy(v => v).ToList();
            double position = q * (sorted.Count - 1);
            int below = (int)Math.Floor(position);
            int above = Math.Min(sorted.Count - 1, below + 1);
            return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
        }

        private bool Success(bool reached, double seconds) => reached && seconds <= SecondsBudget;

        private double ToTarget(bool reached, double seconds) => Success(reached, seconds) ? seconds : SecondsBudget;

        private static (double Median, double Mean) Ratios(IReadOnlyList<List<(double Candidate, double Reference)>> projects)
        {
            var candidate = projects.SelectMany(p => p.Select(s => s.Candidate)).ToList();
            var reference = projects.SelectMany(p => p.Select(s => s.Reference)).ToList();
            return (Quantile(reference, 0.5) / Quantile(candidate, 0.5), reference.Average() / candidate.Average());
        }

        private static double LogChoose(int n, int k)
        {
            double sum = 0;
            for (int i = 1; i <= k; i++) sum += Math.Log(n - k + i) - Math.Log(i);
            return sum;
        }
    }
}
