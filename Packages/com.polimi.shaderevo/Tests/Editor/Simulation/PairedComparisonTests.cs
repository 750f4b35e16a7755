#nullable enable
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Core.Tests.Simulation
{
    /// <summary>The benchmark's paired statistics: exact McNemar, ratios of user-seconds, and a bootstrap over projects.</summary>
    [TestFixture]
    public sealed class PairedComparisonTests
    {
        [Test]
        public void McNemarIsTheExactTwoSidedBinomialTest()
        {
            // The figures for the old suite: 21 sessions succeed only in steady, 14 only in the baseline, p = 0.31.
            Assert.That(PairedComparison.ExactMcNemar(21, 14), Is.EqualTo(0.3105046590790).Within(1e-10));
            Assert.That(PairedComparison.ExactMcNemar(14, 21), Is.EqualTo(PairedComparison.ExactMcNemar(21, 14)), "two-sided");
            Assert.That(PairedComparison.ExactMcNemar(10, 0), Is.EqualTo(2 * System.Math.Pow(0.5, 10)).Within(1e-15));
            Assert.That(PairedComparison.ExactMcNemar(3, 3), Is.EqualTo(1));
            Assert.That(PairedComparison.ExactMcNemar(0, 0), Is.EqualTo(1), "no discordant pair: no evidence either way");
            Assert.That(PairedComparison.ExactMcNemar(400, 300), Is.GreaterThan(0).And.LessThan(0.001), "large counts do not underflow");
        }

        [Test]
        public void PairsAreCountedBySuccessWithinTheSecondsBudget()
        {
            var pairs = new[]
            {
                new SessionPair("a", true, 100, true, 200),
                new SessionPair("a", true, 100, false, 300),
                new SessionPair("b", true, 350, true, 120), // the candidate reached it after the budget: no success
                new SessionPair("b", false, 300, false, 316),
            };
            var comparison = new PairedComparison(pairs, 300);
            Assert.That((comparison.Both, comparison.OnlyCandidate, comparison.OnlyReference, comparison.Neither), Is.EqualTo((1, 1, 1, 1)));
            Assert.That(comparison.Projects, Is.EqualTo(2));
            // Seconds to the target: candidate 100, 100, 300, 300 (median 200, mean 200); reference 200, 300, 120, 300 (median 250, mean 230).
            Assert.That(comparison.MedianRatio, Is.EqualTo(250.0 / 200).Within(1e-12));
            Assert.That(comparison.MeanRatio, Is.EqualTo(230.0 / 200).Within(1e-12));
        }

        [Test]
        public void TheBootstrapResamplesProjectsNotSessions()
        {
            var pairs = Sessions(projects: 12, perProject: 3);
            var once = new PairedComparison(pairs, 300);
            // Every session twice within its project: a resample of projects sees the same pooled values, so
            // the intervals stay; a resample of sessions would draw from twice as many and narrow them.
            var twice = new PairedComparison(pairs.Concat(pairs).ToList(), 300);
            // (Means of the doubled pool are summed in another order: equal up to rounding.)
            Assert.That(twice.MedianRatioInterval.Low, Is.EqualTo(once.MedianRatioInterval.Low).Within(1e-12));
            Assert.That(twice.MedianRatioInterval.High, Is.EqualTo(once.MedianRatioInterval.High).Within(1e-12));
            Assert.That(twice.MeanRatioInterval.Low, Is.EqualTo(once.MeanRatioInterval.Low).Within(1e-12));
            Assert.That(twice.MeanRatioInterval.High, Is.EqualTo(once.MeanRatioInterval.High).Within(1e-12));
            Assert.That(once.MeanRatioInterval.Low, Is.LessThan(once.MeanRatio).And.LessThan(once.MeanRatioInterval.High), "a real spread across projects");
            Assert.That(once.MedianRatioInterval.Low, Is.LessThanOrEqualTo(once.MedianRatio));
            Assert.That(once.MedianRatioInterval.High, Is.GreaterThanOrEqualTo(once.MedianRatio));
        }

        [Test]
        public void OneProjectLeavesNothingToResample()
        {
            var comparison = new PairedComparison(Sessions(projects: 1, perProject: 5), 300);
            Assert.That(comparison.MeanRatioInterval, Is.EqualTo((comparison.MeanRatio, comparison.MeanRatio)));
            Assert.That(comparison.MedianRatioInterval, Is.EqualTo((comparison.MedianRatio, comparison.MedianRatio)));
        }

        [Test]
        public void TheSameSeedGivesTheSameIntervalsAndAnotherSeedOthers()
        {
            var pairs = Sessions(projects: 15, perProject: 4);
            var a = new PairedComparison(pairs, 300, seed: 7);
            var b = new PairedComparison(pairs, 300, seed: 7);
            var c = new PairedComparison(pairs, 300, seed: 8);
            Assert.That(a.MeanRatioInterval, Is.EqualTo(b.MeanRatioInterval));
            Assert.That(a.MeanRatioInterval, Is.Not.EqualTo(c.MeanRatioInterval));
        }

        /// <summary>Sessions whose seconds differ by project (the reference slower on most), made by a fixed rule.</summary>
        private static List<SessionPair> Sessions(int projects, int perProject)
        {
            var pairs = new List<SessionPair>();
            for (int p = 0; p < projects; p++)
                for (int s = 0; s < perProject; s++)
                {
                    double candidate = 60 + 17 * ((p * 7 + s * 3) % 13);
                    double reference = candidate * (0.6 + 0.15 * (p % 7)) + 5 * s;
                    pairs.Add(new SessionPair("project " + p, candidate < 240, candidate, reference < 300, System.Math.Min(reference, 316)));
                }
            return pairs;
        }
    }
}
