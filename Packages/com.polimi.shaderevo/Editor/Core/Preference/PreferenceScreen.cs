#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// The preference model as a pre-screen (<see cref="IOffspringScreen"/>): while the settings' <see cref="SteadyOptions.Screen"/>
    /// is K and the model is confident (<see cref="ModelConfidence"/>), a step breeds K candidates per offspring, and the
    /// screen shows those of highest utility (<see cref="PreferenceModel"/>, fitted to every preference the session's screens
    /// imply, <see cref="ImpliedPreferences"/>) that do not look like each other. Features come from the look check's
    /// previews (<see cref="PreviewFeatures"/>), kept per individual; nothing is drawn at random, so the same history gives the same choice.
    /// </summary>
    public sealed class PreferenceScreen : IOffspringScreen
    {
        private readonly PreviewJudge judge;
        private readonly Func<IReadOnlyList<ScreenRecord>> history;
        private readonly Func<int, GraphDocument> removedGraph;
        private readonly Dictionary<int, double[]> features = new Dictionary<int, double[]>();
        private readonly Dictionary<string, double[]> byFingerprint = new Dictionary<string, double[]>(StringComparer.Ordinal);
        private PreferenceModel? model;

        /// <summary>
        /// A screen seeing previews by <paramref name="judge"/> (the look check's), learning from the session's
        /// <paramref name="history"/> (its screens so far, the current one last), and reading the graph of an individual no
        /// longer a member with <paramref name="removedGraph"/>.
        /// </summary>
        public PreferenceScreen(PreviewJudge judge, Func<IReadOnlyList<ScreenRecord>> history, Func<int, GraphDocument> removedGraph)
        {
            this.judge = judge ?? throw new ArgumentNullException(nameof(judge));
            this.history = history ?? throw new ArgumentNullException(nameof(history));
            this.removedGraph = removedGraph ?? throw new ArgumentNullException(nameof(removedGraph));
        }

        /// <summary>How confident the model of <paramref name="population"/>'s history is now (with the user's <paramref name="userParents"/> for the coming step, if any).</summary>
        public ModelConfidence Confidence(Population population, IReadOnlyList<int>? userParents = null) =>
            ModelConfidence.Of(Preferences(userParents ?? Array.Empty<int>()), id => FeaturesOf(population, id));

        /// <inheritdoc />
        public int Breadth(Population population, EvolutionSettings settings, IReadOnlyList<int> userParents)
        {
            model = null;
            if (!(settings.Steady.Screen is int k)) return 1;
            var preferences = Preferences(userParents);
            if (!ModelConfidence.Of(preferences, id => FeaturesOf(population, id)).Open) return 1;
            model = PreferenceModel.Fit(preferences, id => FeaturesOf(population, id));
            return k;
        }

        /// <inheritdoc />
        public IReadOnlyList<(Candidate Candidate, string Why)> Choose(IReadOnlyList<Candidate> candidates, int count, BreedingRound round)
        {
            var fitted = model ?? throw new InvalidOperationException("the screen chooses only in a step it said to screen");
            var ranked = candidates.Select((c, i) => (Candidate: c, Index: i, Utility: fitted.Utility(FeaturesOf(c.Graph, c.Fingerprint))))
                .OrderByDescending(x => x.Utility).ThenBy(x => x.Index).ToList();
            var chosen = new List<(Candidate Candidate, int Rank, double Utility)>();
            // The best that do not look like one already chosen; then, if too few, the best of the rest.
            for (int rank = 0; rank < ranked.Count && chosen.Count < count; rank++)
            {
                var preview = judge.Preview(ranked[rank].Candidate.Graph, ranked[rank].Candidate.Fingerprint);
                if (chosen.All(c => !PreviewJudge.LookAlike(preview, judge.Preview(c.Candidate.Graph, c.Candidate.Fingerprint), round.Settings)))
                    chosen.Add((ranked[rank].Candidate, rank, ranked[rank].Utility));
            }
            for (int rank = 0; rank < ranked.Count && chosen.Count < count; rank++)
                if (!chosen.Any(c => c.Candidate == ranked[rank].Candidate)) chosen.Add((ranked[rank].Candidate, rank, ranked[rank].Utility));
            return chosen.Select(c => (c.Candidate,
                $"chosen by the preference model: {Ordinal(c.Rank + 1)} of {ranked.Count} candidates (utility {c.Utility.ToString("0.###", CultureInfo.InvariantCulture)})")).ToList();
        }

        /// <summary>Every preference the history implies, the user's parents for the coming step among them.</summary>
        private IReadOnlyList<PairwisePreference> Preferences(IReadOnlyList<int> userParents)
        {
            var screens = history().ToList();
            if (userParents.Count > 0 && screens.Count > 0)
                screens[screens.Count - 1] = screens[screens.Count - 1].WithPicks(userParents.Select(id => (id, PreferenceReason.Parent)));
            return ImpliedPreferences.Of(screens);
        }

        /// <summary>The features of individual <paramref name="id"/>, a member or a removed one, computed once.</summary>
        private double[] FeaturesOf(Population population, int id)
        {
            if (features.TryGetValue(id, out var known)) return known;
            var record = population.Record(id) ?? throw new InvalidOperationException($"#{id} has no record");
            if (record.Document is GraphDocument document) return features[id] = FeaturesOf(document, record.Fingerprint);
            var removed = removedGraph(id);
            return features[id] = FeaturesOf(removed, GraphFingerprint.Of(removed));
        }

        /// <summary>The features of <paramref name="graph"/>, computed once per fingerprint (a chosen candidate's serve it as a member).</summary>
        private double[] FeaturesOf(GraphDocument graph, string fingerprint)
        {
            if (!byFingerprint.TryGetValue(fingerprint, out var known)) byFingerprint[fingerprint] = known = PreviewFeatures.Of(judge.Watched(graph, fingerprint));
            return known;
        }

        private static string Ordinal(int n) => n + (n % 100 / 10 == 1 ? "th" : (n % 10) switch { 1 => "st", 2 => "nd", 3 => "rd", _ => "th" });
    }
}
