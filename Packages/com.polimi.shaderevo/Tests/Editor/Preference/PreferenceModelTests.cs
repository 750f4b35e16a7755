#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Preference;

namespace Polimi.ShaderEvo.Core.Tests.Preference
{
    /// <summary>The Bradley–Terry ideal-point model on synthetic users whose taste is known.</summary>
    [TestFixture]
    public sealed class PreferenceModelTests
    {
        private const int Dimensions = PreviewFeatures.Count;

        /// <summary>
        /// Tiles as previews are: 110 features driven by a few factors of the look (6 here, each feature a random mix of
        /// them plus a little noise). The user's true utility is minus the squared distance of a tile's factors to an ideal
        /// look's (as the simulated user's is minus a distance to its target), the ideal off centre.
        /// </summary>
        private static (List<double[]> Tiles, Func<double[], double> Truth) SyntheticUser(int seed, int count)
        {
            const int factors = 6;
            var random = new Random(seed);
            var mix = Enumerable.Range(0, Dimensions).Select(_ => Enumerable.Range(0, factors).Select(_ => random.NextDouble() * 2 - 1).ToArray()).ToArray();
            var ideal = Enumerable.Range(0, factors).Select(_ => random.NextDouble() - 0.5).ToArray();
            var looks = new Dictionary<double[], double[]>();
            var tiles = new List<double[]>();
            for (int n = 0; n < count; n++)
            {
                var look = Enumerable.Range(0, factors).Select(_ => random.NextDouble() * 2 - 1).ToArray();
                var tile = mix.Select(row => 50 * row.Zip(look, (m, z) => m * z).Sum() + random.NextDouble() - 0.5).ToArray();
                looks[tile] = look;
                tiles.Add(tile);
            }
            return (tiles, t => -looks[t].Zip(ideal, (z, c) => (z - c) * (z - c)).Sum());
        }

        private static List<(double[] Winner, double[] Loser, double Weight)> Pairs(List<double[]> tiles, Func<double[], double> truth, Random random, int count)
        {
            var pairs = new List<(double[], double[], double)>();
            while (pairs.Count < count)
            {
                var a = tiles[random.Next(tiles.Count)];
                var b = tiles[random.Next(tiles.Count)];
                if (a == b) continue;
                pairs.Add(truth(a) > truth(b) ? (a, b, 1.0) : (b, a, 1.0));
            }
            return pairs;
        }

        [Test]
        public void ItRanksAKnownIdealPointPreferenceOnTilesItHasNotSeen()
        {
            var (tiles, truth) = SyntheticUser(3, 120);
            var training = Pairs(tiles.Take(60).ToList(), truth, new Random(5), 300);
            var model = PreferenceModel.Fit(training);
            var unseen = Pairs(tiles.Skip(60).ToList(), truth, new Random(6), 400).Select(p => (p.Winner, p.Loser)).ToList();
            Assert.That(model.Accuracy(unseen), Is.GreaterThan(0.8), "pairwise accuracy on unseen tiles");
            Assert.That(model.Beta, Is.GreaterThan(0), "a taste with an ideal point gives the ideal-point term weight");
            var best = tiles.Skip(60).OrderByDescending(truth).First();
            var worst = tiles.Skip(60).OrderBy(truth).First();
            Assert.That(model.Utility(best), Is.GreaterThan(model.Utility(worst)));
        }

        [Test]
        public void AMonotoneTasteLeavesTheIdealPointTermAtOrNearZero()
        {
            // The user likes more of feature 0, without limit: utility rises with it, so a strong ideal point would misrank the extremes.
            var random = new Random(9);
            var tiles = Enumerable.Range(0, 80).Select(_ => Enumerable.Range(0, Dimensions).Select(_ => random.NextDouble() * 100 - 50).ToArray()).ToList();
            var model = PreferenceModel.Fit(Pairs(tiles, t => t[0], new Random(10), 300));
            var byFeature = tiles.OrderBy(t => t[0]).ToList();
            Assert.That(model.Utility(byFeature[byFeature.Count - 1]), Is.GreaterThan(model.Utility(byFeature[byFeature.Count / 2])), "the most of feature 0 beats the median");
            Assert.That(model.Beta, Is.GreaterThanOrEqualTo(0), "β is never negative");
        }

        [Test]
        public void RepeatedPreferencesCountAsWeightedPairs()
        {
            var (tiles, truth) = SyntheticUser(4, 30);
            var features = tiles.Select((t, i) => (Id: i + 1, Features: t)).ToDictionary(x => x.Id, x => x.Features);
            var preferences = new List<PairwisePreference>();
            var random = new Random(2);
            for (int n = 0; n < 80; n++)
            {
                int a = random.Next(1, 31), b = random.Next(1, 31);
                if (a == b) continue;
                bool aWins = truth(features[a]) > truth(features[b]);
                preferences.Add(new PairwisePreference(aWins ? a : b, aWins ? b : a, n / 10, PreferenceReason.Up));
            }
            var once = PreferenceModel.Fit(preferences, id => features[id]);
            var twice = PreferenceModel.Fit(preferences.Concat(preferences).ToList(), id => features[id]);
            var weighted = PreferenceModel.Fit(preferences.GroupBy(p => (p.Winner, p.Loser)).Select(g => (features[g.Key.Winner], features[g.Key.Loser], 2.0 * g.Count())).ToList());
            Assert.That(twice.Utility(tiles[0]), Is.EqualTo(weighted.Utility(tiles[0])).Within(1e-9), "each pair said twice is the pair at twice the weight");
            Assert.That(twice.Utility(tiles[0]), Is.Not.EqualTo(once.Utility(tiles[0])).Within(1e-9), "saying it twice is more evidence against the same regularisation");
        }
    }
}
