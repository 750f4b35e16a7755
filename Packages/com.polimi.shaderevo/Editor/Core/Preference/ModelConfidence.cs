#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// Whether the preference model may screen a step: fitted without the latest screen's preferences, it must
    /// predict them (the user's latest votes) with an accuracy of at least <see cref="MinAccuracy"/>, from at least
    /// <see cref="MinPreferences"/> earlier ones. A model that cannot tell what the user likes would only
    /// amplify its errors by choosing among more candidates, so until then steps are bred unscreened.
    /// </summary>
    public sealed class ModelConfidence
    {
        /// <summary>The held-out accuracy below which steps are not screened.</summary>
        public const double MinAccuracy = 0.6;

        /// <summary>The fewest preferences, before the latest screen's, that the held-out model is fitted on.</summary>
        public const int MinPreferences = 10;

        private ModelConfidence(int preferences, double? accuracy, int held)
        {
            Preferences = preferences;
            Accuracy = accuracy;
            HeldOut = held;
        }

        /// <summary>The preferences the session's screens imply, all of them.</summary>
        public int Preferences { get; }

        /// <summary>How many of them are the latest screen's, which the held-out model predicts.</summary>
        public int HeldOut { get; }

        /// <summary>The share of the latest screen's preferences the model fitted on the earlier ones predicts; null while there are too few.</summary>
        public double? Accuracy { get; }

        /// <summary>Whether steps are screened now.</summary>
        public bool Open => Accuracy is double accuracy && accuracy >= MinAccuracy;

        /// <summary>The confidence in a model of <paramref name="preferences"/> (oldest screen first), each individual described by <paramref name="features"/>.</summary>
        public static ModelConfidence Of(IReadOnlyList<PairwisePreference> preferences, Func<int, double[]> features)
        {
            if (preferences.Count == 0) return new ModelConfidence(0, null, 0);
            int latest = preferences.Max(p => p.Screen);
            var earlier = preferences.Where(p => p.Screen != latest).ToList();
            var held = preferences.Where(p => p.Screen == latest).ToList();
            if (earlier.Count < MinPreferences) return new ModelConfidence(preferences.Count, null, held.Count);
            var model = PreferenceModel.Fit(earlier, features);
            return new ModelConfidence(preferences.Count, model.Accuracy(held.Select(p => (features(p.Winner), features(p.Loser))).ToList()), held.Count);
        }

        /// <summary>What the window and the CLI say of it.</summary>
        public override string ToString()
        {
            if (Accuracy is double accuracy)
                return $"accuracy {accuracy.ToString("0.00", CultureInfo.InvariantCulture)} on the latest {HeldOut} preferences"
                    + (Open ? "" : $" (under {MinAccuracy.ToString("0.0", CultureInfo.InvariantCulture)}: not screening)");
            return $"too few votes yet ({Preferences} preferences; the model needs {MinPreferences} before the latest screen's)";
        }
    }
}
