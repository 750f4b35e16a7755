using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Metrics;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Upgrade;

namespace Polimi.ShaderEvo.Core.Tests.Evolution
{
    /// <summary>Breeding with the preview check: the tiles a user sees are distinct pictures.</summary>
    public class PreviewBreedingTests
    {
        [TestCase("github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph")]
        [TestCase("github-daniel-ilett-shader-graph-basics-2022-3/FresnelHighlight.shadergraph")]
        [TestCase("github-alansley-UnityShaderGraphDemos/ForceFieldIntersection.shadergraph")]
        public void ThirtyStepsShowNewPictures(string seed)
        {
            var settings = new EvolutionSettings { PopulationSize = 8 };
            var judge = new PreviewJudge();
            var breeder = new SteadyScheme(NodeCatalog.Default, judge);
            var (population, start) = breeder.Start(settings, new[] { (LegacyUpgrader.LoadMultiJson(Corpus.PathOf(seed)), seed) }, new Random(3));
            var random = new Random(5);
            int offspring = 0, wasted = 0, alike = 0, lookDiscards = 0;
            for (int step = 0; step < 30; step++)
            {
                var outcome = breeder.Breed(population, settings, null, random);
                lookDiscards += outcome.Discarded.Count(d => d.Reason == DiscardReason.Wasted || d.Reason == DiscardReason.LookAlike);
                var children = outcome.Added.Select(id => population.Member(id)!).ToList();
                foreach (var child in children)
                {
                    offspring++;
                    // Judged afresh here: against both parents and the sibling, with the documented metrics.
                    var image = new PreviewRenderer(child.Document!).Render(new PreviewSettings { Size = PreviewJudge.TileSize });
                    if (ImageMetrics.Degenerate(image, settings.Steady.FlatSpread) != null) wasted++;
                    var others = outcome.Parents.Select(p => population.Record(p)!).Concat(children.Where(c => c != child));
                    if (others.Any(o => ImageMetrics.Distance(image, new PreviewRenderer(o.Document!).Render(new PreviewSettings { Size = PreviewJudge.TileSize })) < settings.Steady.LookAlikeDistance))
                        alike++;
                }
            }
            Assert.That(offspring, Is.EqualTo(60));
            Assert.That(wasted + alike, Is.LessThanOrEqualTo(offspring * 5 / 100), $"{wasted} wasted and {alike} look-alike tiles of {offspring}");
            Assert.That(lookDiscards, Is.GreaterThan(0), "the check turned attempts down on the way (else this seed tests nothing)");
        }

        [Test]
        public void WithoutTheCheckTheSameSeedShowsRepeats()
        {
            // The contrast that makes the check worth its cost: the same session without it repeats pictures.
            string seed = "github-alansley-UnityShaderGraphDemos/ForceFieldIntersection.shadergraph";
            var settings = new EvolutionSettings { PopulationSize = 8, Steady = { LookCheck = false } };
            var breeder = new SteadyScheme(NodeCatalog.Default, new PreviewJudge());
            var (population, _) = breeder.Start(settings, new[] { (LegacyUpgrader.LoadMultiJson(Corpus.PathOf(seed)), seed) }, new Random(3));
            var random = new Random(5);
            int repeats = 0;
            for (int step = 0; step < 10; step++)
            {
                var outcome = breeder.Breed(population, settings, null, random);
                Assert.That(outcome.Discarded.Where(d => d.Reason == DiscardReason.Wasted || d.Reason == DiscardReason.LookAlike), Is.Empty, "the check is off");
                foreach (var id in outcome.Added)
                {
                    var image = new PreviewRenderer(population.Member(id)!.Document!).Render(new PreviewSettings { Size = PreviewJudge.TileSize });
                    if (outcome.Parents.Any(p => ImageMetrics.Distance(image, new PreviewRenderer(population.Record(p)!.Document!).Render(new PreviewSettings { Size = PreviewJudge.TileSize })) < settings.Steady.LookAlikeDistance)
                        || ImageMetrics.Degenerate(image, settings.Steady.FlatSpread) != null)
                        repeats++;
                }
            }
            Assert.That(repeats, Is.GreaterThan(5));
        }

        [Test]
        public void WhenEveryAttemptLooksAlikeTheMostDifferentStandIn()
        {
            // A threshold no two previews pass: every attempt is turned down, and the step still breeds.
            string seed = "github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph";
            var settings = new EvolutionSettings { PopulationSize = 6 };
            var breeder = new SteadyScheme(NodeCatalog.Default, new PreviewJudge());
            var (population, _) = breeder.Start(settings, new[] { (LegacyUpgrader.LoadMultiJson(Corpus.PathOf(seed)), seed) }, new Random(3));
            settings.Steady.LookAlike = LookAlikeMeasure.TileDistance;
            settings.Steady.LookAlikeDistance = 1.0;
            var outcome = breeder.Breed(population, settings, null, new Random(8));
            Assert.That(outcome.Added, Has.Count.EqualTo(2));
            Assert.That(outcome.Discarded.Count(d => d.Reason == DiscardReason.Wasted || d.Reason == DiscardReason.LookAlike),
                Is.EqualTo(2 * Breeder.AttemptsPerOffspring - outcome.Discarded.Count(d => d.Reason == DiscardReason.Copy)));
            foreach (var id in outcome.Added)
                Assert.That(population.Member(id)!.Operations.Last(), Does.StartWith("kept for want of a better one: the most different of its step's attempts"));
            Assert.That(outcome.Added.Select(id => population.Member(id)!.Fingerprint).Distinct().Count(), Is.EqualTo(2), "still two new graphs");
        }
    }
}
