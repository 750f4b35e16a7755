#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Preference;

namespace Polimi.ShaderEvo.Core.Tests.Preference
{
    /// <summary>The confidence gate, both ways: a model that predicts the latest votes screens, one that does not, or knows too little, does not.</summary>
    [TestFixture]
    public sealed class ModelConfidenceTests
    {
        private static readonly Dictionary<int, double[]> Features = Enumerable.Range(1, 40).ToDictionary(id => id,
            id => Enumerable.Range(0, PreviewFeatures.Count).Select(i => i == 0 ? (double)id : Math.Sin(id * 7.3 + i)).ToArray());

        /// <summary>Preferences over <paramref name="screens"/> screens where the higher feature 0 wins, except on the latest when <paramref name="latestReversed"/>.</summary>
        private static List<PairwisePreference> Preferences(int screens, int perScreen, bool latestReversed)
        {
            var random = new Random(1);
            var preferences = new List<PairwisePreference>();
            for (int screen = 0; screen < screens; screen++)
                for (int n = 0; n < perScreen; n++)
                {
                    int a = random.Next(1, 41), b = random.Next(1, 41);
                    if (a == b) continue;
                    bool reversed = latestReversed && screen == screens - 1;
                    int winner = (a > b) != reversed ? a : b;
                    preferences.Add(new PairwisePreference(winner, winner == a ? b : a, screen, PreferenceReason.Up));
                }
            return preferences;
        }

        [Test]
        public void AModelThatPredictsTheLatestVotesScreens()
        {
            var confidence = ModelConfidence.Of(Preferences(4, 15, latestReversed: false), id => Features[id]);
            Assert.That(confidence.Accuracy, Is.GreaterThanOrEqualTo(ModelConfidence.MinAccuracy));
            Assert.That(confidence.Open, Is.True);
            Assert.That(confidence.HeldOut, Is.GreaterThan(0).And.LessThan(confidence.Preferences));
        }

        [Test]
        public void AModelTheLatestVotesContradictDoesNotScreen()
        {
            var confidence = ModelConfidence.Of(Preferences(4, 15, latestReversed: true), id => Features[id]);
            Assert.That(confidence.Accuracy, Is.LessThan(ModelConfidence.MinAccuracy));
            Assert.That(confidence.Open, Is.False);
            Assert.That(confidence.ToString(), Does.Contain("not screening"));
        }

        [Test]
        public void TooFewEarlierPreferencesDoNotScreen()
        {
            // Everything on one screen: nothing earlier to fit the held-out model on.
            var oneScreen = ModelConfidence.Of(Preferences(1, 40, latestReversed: false), id => Features[id]);
            Assert.That(oneScreen.Accuracy, Is.Null);
            Assert.That(oneScreen.Open, Is.False);
            var fewEarlier = ModelConfidence.Of(Preferences(2, ModelConfidence.MinPreferences - 2, latestReversed: false), id => Features[id]);
            Assert.That(fewEarlier.Open, Is.False, "fewer than the minimum before the latest screen");
            Assert.That(ModelConfidence.Of(new List<PairwisePreference>(), id => Features[id]).Open, Is.False, "no votes at all");
            Assert.That(fewEarlier.ToString(), Does.Contain("too few votes"));
        }
    }
}
