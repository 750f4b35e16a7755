#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Refine;

namespace Polimi.ShaderEvo.Core.Tests.Refine
{
    /// <summary>The preference model and the line search on synthetic tastes whose optimum is known.</summary>
    [TestFixture]
    public sealed class LineSearchTests
    {
        private static double Distance(double[] a, double[] b) => Math.Sqrt(a.Zip(b, (x, y) => (x - y) * (x - y)).Sum());

        /// <summary>A user who picks the variant nearest a hidden point: the refine after <paramref name="picks"/> picks.</summary>
        private static RefineState Run(double[] start, double[] hidden, int picks, int seed)
        {
            var state = RefineState.Start(1, start, SequentialLineSearch.DefaultStripSize, seed);
            for (int i = 0; i < picks; i++)
            {
                var strip = state.Current.Points;
                int nearest = Enumerable.Range(0, strip.Count).OrderBy(k => Distance(strip[k], hidden)).First();
                state = state.Pick(nearest + 1);
            }
            return state;
        }

        [TestCase(2, 1)]
        [TestCase(2, 5)]
        [TestCase(4, 2)]
        [TestCase(4, 6)]
        [TestCase(6, 3)]
        [TestCase(6, 7)]
        [TestCase(8, 4)]
        [TestCase(8, 8)]
        public void PicksNearAHiddenPointConvergeOnIt(int dimensions, int seed)
        {
            var random = new SessionRandom(100 + seed);
            var hidden = Enumerable.Range(0, dimensions).Select(_ => 0.1 + 0.8 * random.NextDouble()).ToArray();
            var start = Enumerable.Range(0, dimensions).Select(_ => random.NextDouble()).ToArray();
            double before = Distance(start, hidden);
            var distances = new List<double>();
            var state = RefineState.Start(1, start, SequentialLineSearch.DefaultStripSize, seed);
            for (int i = 0; i < 30; i++)
            {
                var strip = state.Current.Points;
                int nearest = Enumerable.Range(0, strip.Count).OrderBy(k => Distance(strip[k], hidden)).First();
                state = state.Pick(nearest + 1);
                distances.Add(Distance(state.Current.Points[0], hidden));
            }
            TestContext.WriteLine($"d={dimensions} start {before:0.###}: " + string.Join(" ", distances.Select(d => d.ToString("0.###"))));
            Assert.That(distances.Last(), Is.LessThan(0.1 * Math.Sqrt(dimensions)), "the best point ends near the hidden one");
            Assert.That(distances.Last(), Is.LessThan(before / 3));
        }

        [Test]
        public void TheModelPrefersTheWinnersAndRefitsToTheSameNumbers()
        {
            var points = new[] { new[] { 0.1, 0.2 }, new[] { 0.5, 0.5 }, new[] { 0.9, 0.7 }, new[] { 0.3, 0.8 } };
            var preferences = new[] { (1, 0), (1, 2), (1, 3), (3, 0) };
            var a = GaussianPreferenceModel.Fit(points, preferences, 0.3);
            var b = GaussianPreferenceModel.Fit(points.Select(p => p.ToArray()).ToArray(), preferences, 0.3);
            Assert.That(a.Utility(1), Is.GreaterThan(a.Utility(0)).And.GreaterThan(a.Utility(2)).And.GreaterThan(a.Utility(3)));
            Assert.That(a.Utility(3), Is.GreaterThan(a.Utility(0)));
            Assert.That(Enumerable.Range(0, 4).Select(b.Utility), Is.EqualTo(Enumerable.Range(0, 4).Select(a.Utility)), "the same data, the same fit, bit for bit");
            Assert.That(a.Variance(points[1]), Is.LessThan(a.Variance(new[] { 0.95, 0.05 })), "surer where it has seen picks");
            Assert.That(a.ExpectedImprovement(new[] { 0.95, 0.05 }, a.Utility(1)), Is.GreaterThan(0));
        }

        [Test]
        public void TheSamePicksGiveTheSameStrips()
        {
            var start = new[] { 0.5, 0.5, 0.5 };
            var hidden = new[] { 0.2, 0.7, 0.4 };
            var a = Run(start, hidden, 6, 9);
            var b = Run(start, hidden, 6, 9);
            Assert.That(a.Rounds.Select(r => r.Points), Is.EqualTo(b.Rounds.Select(r => r.Points)));
            Assert.That(Run(start, hidden, 6, 10).Current.Points, Is.Not.EqualTo(a.Current.Points), "another seed, other lines");
        }
    }
}
