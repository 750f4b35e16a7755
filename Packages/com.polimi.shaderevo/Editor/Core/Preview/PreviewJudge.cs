#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview.Metrics;
using Polimi.ShaderEvo.Core.Preview.Textures;

namespace Polimi.ShaderEvo.Core.Preview
{
    /// <summary>
    /// Judges graphs by their software previews (a small sphere tile): whether one would waste a
    /// place on the user's screen because it shows nothing, one flat colour or broken values, or
    /// looks like another individual. A preview that had to stand in a neutral value for something
    /// (a custom function, a sub-graph not found) is no evidence, so such a graph is never turned down.
    /// Previews are rendered once per graph fingerprint and kept, so each member is rendered once
    /// however many steps compare against it. As an offspring filter it is the look check: while the
    /// settings' <see cref="SteadyOptions.LookCheck"/> is on, such an offspring is bred again, and when
    /// the attempts run out the most different of them stand in (wasted pictures last).
    /// </summary>
    public sealed class PreviewJudge : IOffspringFilter
    {
        /// <summary>The tile size judged, in pixels: enough for the metrics, cheap to render.</summary>
        public const int TileSize = 48;

        /// <summary>The times, in seconds, a person watching a moving tile sees of it (the simulated user and the preference model look at these).</summary>
        public static readonly IReadOnlyList<float> Frames = new[] { 0f, 0.5f, 1f };

        private readonly PreviewResources resources;
        private readonly PreviewSettings tile = new PreviewSettings { Size = TileSize };

        /// <summary>How many previews the judge keeps, and as many moving graphs' other frames: a few steps' candidates besides the members (about 0.1 MB each).</summary>
        public const int Kept = 256;

        private readonly LeastRecentlyUsed<string, (PreviewImage Image, bool Exact, bool Animated)> previews = new LeastRecentlyUsed<string, (PreviewImage, bool, bool)>(Kept, System.StringComparer.Ordinal);
        private readonly LeastRecentlyUsed<(string Fingerprint, float Time), PreviewImage> moments = new LeastRecentlyUsed<(string, float), PreviewImage>(Kept);

        /// <summary>A judge rendering with <paramref name="resources"/> (the project's textures and sub-graphs; none by default).</summary>
        public PreviewJudge(PreviewResources? resources = null) => this.resources = resources ?? PreviewResources.None;

        /// <summary>The preview of <paramref name="document"/>, whose fingerprint is <paramref name="fingerprint"/>.</summary>
        public PreviewImage Preview(GraphDocument document, string fingerprint) => Rendered(document, fingerprint).Image;

        /// <summary>Whether the preview of <paramref name="document"/> changes with the time (<see cref="PreviewRenderer.Animated"/>).</summary>
        public bool Animated(GraphDocument document, string fingerprint) => Rendered(document, fingerprint).Animated;

        /// <summary>
        /// What a person watching the tile of <paramref name="document"/> sees: its previews at <see cref="Frames"/> when it moves
        /// (the other frames rendered once and kept, <see cref="Kept"/>), else the one at time 0 (the judge's scene has no moving light).
        /// </summary>
        public IReadOnlyList<PreviewImage> Watched(GraphDocument document, string fingerprint)
        {
            var still = Preview(document, fingerprint);
            if (!Animated(document, fingerprint)) return new[] { still };
            PreviewRenderer? renderer = null; // compiled once, for the frames not kept
            var frames = new PreviewImage[Frames.Count];
            for (int f = 0; f < frames.Length; f++)
            {
                float time = Frames[f];
                if (time == 0) frames[f] = still;
                else if (!moments.TryGet((fingerprint, time), out frames[f]))
                {
                    renderer ??= new PreviewRenderer(document, resources);
                    frames[f] = renderer.Render(new PreviewSettings { Size = TileSize, Time = time, Mesh = tile.Mesh });
                    moments.Set((fingerprint, time), frames[f]);
                }
            }
            return frames;
        }

        private (PreviewImage Image, bool Exact, bool Animated) Rendered(GraphDocument document, string fingerprint)
        {
            if (!previews.TryGet(fingerprint, out var rendered))
            {
                var renderer = new PreviewRenderer(document, resources);
                rendered = (renderer.Render(tile), renderer.Warnings.Count == 0, renderer.Animated);
                previews.Set(fingerprint, rendered);
            }
            return rendered;
        }

        /// <inheritdoc />
        public FilterVerdict Judge(Candidate candidate, BreedingRound round)
        {
            if (!round.Settings.Steady.LookCheck) return FilterVerdict.Pass;
            var (problem, wasted, nearest) = Judge(candidate.Graph, candidate.Fingerprint, round.Others, round.Settings);
            if (problem == null) return FilterVerdict.Pass;
            return wasted ? FilterVerdict.Spare(DiscardReason.Wasted, problem, -1) : FilterVerdict.Spare(DiscardReason.LookAlike, problem, nearest);
        }

        /// <summary>
        /// Why <paramref name="candidate"/> should be bred again (null when it may stay), judged with
        /// <paramref name="settings"/>' thresholds against <paramref name="others"/>; whether its preview is
        /// wasted (rather than a look-alike); and its difference from the nearest of them, by the settings' look-alike measure.
        /// </summary>
        public (string? Problem, bool Wasted, double Nearest) Judge(GraphDocument candidate, string print, IEnumerable<Individual> others, EvolutionSettings settings)
        {
            var (image, exact, _) = Rendered(candidate, print);
            double nearest = double.PositiveInfinity;
            if (!exact) return (null, false, nearest);
            Individual? closest = null;
            foreach (var other in others)
            {
                if (other.Document == null) continue;
                double distance = Difference(image, Preview(other.Document, other.Fingerprint), settings.Steady.LookAlike);
                if (distance < nearest)
                {
                    nearest = distance;
                    closest = other;
                }
            }
            if (ImageMetrics.Degenerate(image, settings.Steady.FlatSpread) is string wasted) return ($"its preview is wasted: {wasted}", true, nearest);
            bool local = settings.Steady.LookAlike == LookAlikeMeasure.LargestLocalChange;
            if (closest != null && nearest < LookAlikeBelow(settings))
                return ($"its preview looks like {closest}'s ({(local ? "largest local change" : "distance")} {nearest.ToString("0.####", System.Globalization.CultureInfo.InvariantCulture)}{(local ? " ΔE" : "")})", false, nearest);
            return (null, false, nearest);
        }

        /// <summary>Whether previews <paramref name="a"/> and <paramref name="b"/> are the same picture by <paramref name="settings"/>' look-alike rule.</summary>
        public static bool LookAlike(PreviewImage a, PreviewImage b, EvolutionSettings settings) => Difference(a, b, settings.Steady.LookAlike) < LookAlikeBelow(settings);

        /// <summary>The difference, by the settings' measure, below which two previews look alike.</summary>
        private static double LookAlikeBelow(EvolutionSettings settings) =>
            settings.Steady.LookAlike == LookAlikeMeasure.LargestLocalChange ? settings.Steady.LocalLookAlike : settings.Steady.LookAlikeDistance;

        /// <summary>How different two previews are by <paramref name="measure"/>: the tile's image distance, or the largest local change in ΔE.</summary>
        public static double Difference(PreviewImage a, PreviewImage b, LookAlikeMeasure measure) =>
            measure == LookAlikeMeasure.LargestLocalChange ? ImageMetrics.LargestLocalChange(a, b) : ImageMetrics.Distance(a, b);
    }
}
