#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Metrics;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Preview
{
    /// <summary>
    /// No near-copies on screen (issue 21, deliverable 7): the look-alike rule against what a person calls the same picture.
    /// The session is the issue's: 8 tiles from the mixed-reality example's InteractablePrimitive, default settings, one to
    /// three random votes a step, 30 steps. A near-copy is an offspring within 1% mean sRGB of a parent at 64 px.
    /// </summary>
    [TestFixture]
    public sealed class NearCopyTests
    {
        private const string Seed = "github-Unity-Technologies-mr-example-meta-openxr/InteractablePrimitive.shadergraph";

        /// <summary>The mean absolute sRGB difference of two previews over the whole tile, 0..1, as a person compares two tiles.</summary>
        private static double MeanRgb(PreviewImage a, PreviewImage b)
        {
            byte[] x = a.ToSrgbBytes(), y = b.ToSrgbBytes();
            double sum = 0;
            for (int p = 0; p < a.Width * a.Height; p++)
                for (int k = 0; k < 3; k++) sum += Math.Abs(x[p * 4 + k] - y[p * 4 + k]) / 255.0;
            return sum / (a.Width * a.Height * 3);
        }

        /// <summary>Runs the issue's session with <paramref name="steady"/> changed; the near-copies it showed, as "#child of #parent".</summary>
        private static List<string> NearCopies(Action<SteadyOptions> steady, int seed)
        {
            var settings = new EvolutionSettings { PopulationSize = 8, RngSeed = seed };
            steady(settings.Steady);
            var session = EvolutionSession.InMemory("near copies", settings, new[] { (GraphDocument.Load(Corpus.PathOf(Seed)), "InteractablePrimitive") }, new PreviewJudge());
            var votes = new Random(seed);
            var large = new Dictionary<int, PreviewImage>();
            PreviewImage At64(Individual member) =>
                large.TryGetValue(member.Id, out var image) ? image : large[member.Id] = new PreviewRenderer(member.Document!).Render(new PreviewSettings { Size = 64 });
            var copies = new List<string>();
            for (int step = 1; step <= 30; step++)
            {
                for (int n = 1 + votes.Next(3); n > 0; n--)
                    session.Rate(session.Members[votes.Next(session.Members.Count)].Id, votes.Next(2) == 0 ? Vote.Up : Vote.Down);
                var members = session.Members.ToList();
                var outcome = session.Breed();
                foreach (var id in outcome.Added)
                    foreach (var parent in outcome.Parents.Select(p => members.First(m => m.Id == p)))
                        if (MeanRgb(At64(session.Member(id)), At64(parent)) < 0.01) copies.Add($"#{id} of {parent}");
            }
            return copies;
        }

        [Test]
        public void TheLocalMeasureKeepsTheIssuesNearCopiesOffTheScreen()
        {
            var before = NearCopies(s => { s.LookAlike = LookAlikeMeasure.TileDistance; s.Screen = null; }, 2);
            Assert.That(before.Count, Is.GreaterThanOrEqualTo(5), "the issue's defaults (the tile distance, no pre-screen) show near-copies: " + string.Join(", ", before));
            var tileOnly = NearCopies(s => s.LookAlike = LookAlikeMeasure.TileDistance, 2);
            Assert.That(tileOnly, Is.Not.Empty, "the pre-screen alone does not keep them off: " + string.Join(", ", tileOnly));
            Assert.That(new SteadyOptions().LookAlike, Is.EqualTo(LookAlikeMeasure.LargestLocalChange));
            // With today's defaults one tile under 1% mean RGB of its parent reaches the screen: #49 gains a highlight its
            // parent #37 lacks (smoothness 0.31 -> 0.60, largest local change 14.8 ΔE), which a person sees (by eye, docs/look-alike.md).
            var defaults = NearCopies(_ => { }, 2);
            Assert.That(defaults, Is.SubsetOf(new[] { "#49 of #37" }), "today's defaults, the largest local change under 8 ΔE, keep the same pictures off");
        }

        /// <summary>A 48x48 tile of one grey, all object; <paramref name="change"/> edits its linear pixels.</summary>
        private static PreviewImage Tile(Action<float[]>? change = null)
        {
            var image = new PreviewImage(48, 48);
            for (int p = 0; p < 48 * 48; p++)
            {
                for (int k = 0; k < 3; k++) image.Pixels[p * 4 + k] = 0.2f;
                image.Pixels[p * 4 + 3] = 1;
                image.Covered[p] = true;
            }
            change?.Invoke(image.Pixels);
            return image;
        }

        [Test]
        public void ANewHighlightIsAChangeAndAFaintShiftIsNot()
        {
            var plain = Tile();
            // A 4x4 highlight: what a person sees at once, and under 1% of the tile.
            var highlight = Tile(pixels =>
            {
                for (int y = 10; y < 14; y++)
                    for (int x = 10; x < 14; x++)
                        for (int k = 0; k < 3; k++) pixels[(y * 48 + x) * 4 + k] = 1;
            });
            // The whole sphere a shade lighter: the same picture.
            var shifted = Tile(pixels =>
            {
                for (int p = 0; p < 48 * 48; p++)
                    for (int k = 0; k < 3; k++) pixels[p * 4 + k] = 0.212f;
            });
            Assert.That(ImageMetrics.LargestLocalChange(plain, plain), Is.EqualTo(0));
            Assert.That(ImageMetrics.LargestLocalChange(plain, highlight), Is.GreaterThan(8), "a highlight is a local change");
            Assert.That(ImageMetrics.LargestLocalChange(plain, shifted), Is.LessThan(8), "a faint shift is none");
            var steady = new SteadyOptions();
            Assert.That(PreviewJudge.Difference(plain, shifted, LookAlikeMeasure.TileDistance), Is.GreaterThanOrEqualTo(steady.LookAlikeDistance),
                "today's rule calls the faint shift a change, which is how near-copies reach the screen");
            Assert.That(PreviewJudge.Difference(plain, shifted, LookAlikeMeasure.LargestLocalChange), Is.LessThan(steady.LocalLookAlike));
            Assert.That(PreviewJudge.Difference(plain, highlight, LookAlikeMeasure.LargestLocalChange), Is.GreaterThanOrEqualTo(steady.LocalLookAlike));
        }
    }
}
