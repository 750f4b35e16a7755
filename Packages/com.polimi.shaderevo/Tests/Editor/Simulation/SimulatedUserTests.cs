#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Metrics;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Simulation
{
    /// <summary>The simulated user applies its documented rule, screen by screen, and is deterministic.</summary>
    [TestFixture]
    public sealed class SimulatedUserTests
    {
        private const string Project = "github-daniel-ilett-shader-graph-basics-2022-3/";
        private static readonly string[] Tiles = { "DiffuseLight", "LightingExample", "TextureNormals", "FresnelHighlight", "TextureExample" };
        private const string Target = "SpecularLight";

        private static GraphDocument Load(string name) => GraphDocument.Load(Corpus.PathOf(Project + name + ".shadergraph"));

        /// <summary>A session in memory whose first screen is the five tiles, as seeds, in order (ids 1 to 5).</summary>
        private static EvolutionSession Screen(SessionMode mode) => EvolutionSession.InMemory("simulated", new EvolutionSettings { PopulationSize = Tiles.Length, Mode = mode },
            Tiles.Select(name => (Load(name), name)).ToList(), new PreviewJudge());

        private static (int Ups, int Downs, bool Saved) Votes(EvolutionSession session, int id)
        {
            var record = session.Record(id);
            return (record.Ups, record.Downs, record.Saved);
        }

        /// <summary>
        /// The tiles' ids from closest to farthest, ranked here by rendering each preview and measuring it against the
        /// target's over the object, at 0, 0.5 and 1 s when either moves (two of the tiles scroll a texture with Time).
        /// </summary>
        private static List<(int Id, double Distance)> Ranked()
        {
            var target = Load(Target);
            PreviewImage Render(GraphDocument graph, float time) => new PreviewRenderer(graph).Render(new PreviewSettings { Size = PreviewJudge.TileSize, Time = time });
            double Seen(GraphDocument tile)
            {
                var times = new PreviewRenderer(tile).Animated || new PreviewRenderer(target).Animated ? new[] { 0f, 0.5f, 1f } : new[] { 0f };
                return times.Average(t => ImageMetrics.ObjectDistance(Render(tile, t), Render(target, t)));
            }
            return Tiles.Select((name, i) => (i + 1, Seen(Load(name)))).OrderBy(x => x.Item2).ThenBy(x => x.Item1).ToList();
        }

        private static SimulationResult Run(EvolutionSession session, UserRule rule) => new SimulatedUser(Load(Target), new PreviewJudge(), rule).Run(session);

        [Test]
        public void ThumbsUpTheClosestAndDownTheFarthest()
        {
            var ranked = Ranked();
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 10, MaxSteps = 0 });
            Assert.That(Votes(session, ranked[0].Id), Is.EqualTo((1, 0, false)));
            Assert.That(Votes(session, ranked[1].Id), Is.EqualTo((1, 0, false)));
            Assert.That(Votes(session, ranked[2].Id), Is.EqualTo((0, 0, false)));
            Assert.That(Votes(session, ranked[3].Id), Is.EqualTo((0, 1, false)));
            Assert.That(Votes(session, ranked[4].Id), Is.EqualTo((0, 1, false)));
            Assert.That(result.Reached, Is.False);
            Assert.That(result.Actions, Is.EqualTo(4));
            Assert.That(result.Steps, Is.EqualTo(0));
            Assert.That(result.Stop, Does.Contain("step limit"));
            Assert.That(result.BestId, Is.EqualTo(ranked[0].Id));
            Assert.That(result.BestDistance, Is.EqualTo(ranked[0].Distance).Within(1e-12));
            Assert.That(result.Screens.Select(s => s.Actions), Is.EqualTo(new[] { 4 }));
        }

        [Test]
        public void NeverVotesTwiceTheSameWayOnATile()
        {
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 40, MaxSteps = 4 });
            Assert.That(result.Steps, Is.EqualTo(4), "the session bred through every screen");
            Assert.That(session.Records.All(r => r.Ups <= 1 && r.Downs <= 1), Is.True, "a tile that stays on screen is not voted on again");
            Assert.That(result.Screens.Sum(s => s.Actions), Is.EqualTo(session.Records.Sum(r => r.Ups + r.Downs)), "every action is a vote the session recorded");
        }

        [Test]
        public void WithoutThumbsDownOnlyTheClosestAreMarked()
        {
            var ranked = Ranked();
            var session = Screen(SessionMode.Baseline);
            Assert.That(session.Scheme.TakesDownVotes, Is.False);
            Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 10, MaxSteps = 0 });
            Assert.That(session.Members.Where(m => m.Ups > 0).Select(m => m.Id), Is.EquivalentTo(new[] { ranked[0].Id, ranked[1].Id }));
            Assert.That(session.Members.Sum(m => m.Downs), Is.EqualTo(0));
        }

        [Test]
        public void PicksTheTwoClosestAsParentsEveryFewScreens()
        {
            var ranked = Ranked();
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { LikeMargin = null, Votes = 1, PickEvery = 1, Threshold = 0, SaveDistance = 0, Budget = 20, MaxSteps = 1 });
            Assert.That(session.Steps[1].Parents, Is.EqualTo(new[] { ranked[0].Id, ranked[1].Id }));
            Assert.That(session.Steps[1].ChosenByUser, Is.True);
            Assert.That(session.Records.Sum(r => r.Ups + r.Downs), Is.EqualTo(0), "a pick screen has no votes");
            // Both screens are picks, two actions each (the last one's step is never taken: the step limit).
            Assert.That(result.Screens.Select(s => s.Actions), Is.EqualTo(new[] { 2, 2 }));
            Assert.That(result.Actions, Is.EqualTo(4));
        }

        [Test]
        public void SaysMoreLikeThisOfAClearlyClosestTileAsOneActionOnlyWhenAsked()
        {
            var ranked = Ranked();
            double gap = ranked[1].Distance - ranked[0].Distance;
            Assert.That(gap, Is.GreaterThan(0.001), "the first screen has a clearly closest tile");
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { Votes = 2, PickEvery = 1, Threshold = 0, SaveDistance = 0, Budget = 20, MaxSteps = 1, LikeMargin = gap / 2 });
            Assert.That(session.Steps[1].Liked, Is.True, "the closest beats the second by more than the margin");
            Assert.That(session.Steps[1].Parents, Is.EqualTo(new[] { ranked[0].Id }));
            Assert.That(session.Steps[1].Added.Count, Is.EqualTo(3), "population 5 - 2");
            Assert.That(result.Screens[0].Actions, Is.EqualTo(1), "one action, instead of the pick's two");
            Assert.That(session.Records.Sum(r => r.Ups + r.Downs), Is.EqualTo(0), "and no votes on that screen");

            Assert.That(new UserRule().LikeMargin, Is.EqualTo(UserRule.DefaultLikeMargin), "on by default");
            foreach (var rule in new[] { new UserRule { LikeMargin = gap * 2 }, new UserRule { LikeMargin = null } })
            {
                var other = Screen(SessionMode.Steady);
                rule.PickEvery = 1;
                rule.Threshold = rule.SaveDistance = 0;
                rule.MaxSteps = 1;
                Run(other, rule);
                Assert.That(other.Steps[1].Liked, Is.False, rule.LikeMargin == null ? "not when off" : "not when the lead is under the margin");
                Assert.That(other.Steps[1].Parents, Is.EqualTo(new[] { ranked[0].Id, ranked[1].Id }));
            }
            var baseline = Screen(SessionMode.Baseline);
            Run(baseline, new UserRule { PickEvery = 1, Threshold = 0, SaveDistance = 0, MaxSteps = 1, LikeMargin = gap / 2 });
            Assert.That(baseline.Steps[1].Liked, Is.False, "the baseline has no such step, so the user does not ask for it");
        }

        [Test]
        public void StopsWithinTheBudget()
        {
            var ranked = Ranked();
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 3, MaxSteps = 10 });
            Assert.That(new[] { ranked[0].Id, ranked[1].Id, ranked[3].Id, ranked[4].Id }.Select(id => Votes(session, id)),
                Is.EqualTo(new[] { (1, 0, false), (1, 0, false), (0, 0, false), (0, 1, false) }), "the farthest is voted down first");
            Assert.That(result.Actions, Is.EqualTo(3));
            Assert.That(result.Steps, Is.EqualTo(0));
            Assert.That(result.Reached, Is.False);
            Assert.That(result.Stop, Does.Contain("budget"));
        }

        [Test]
        public void SavesAClosePreviewAndStopsAtTheThreshold()
        {
            var ranked = Ranked();
            var saving = Screen(SessionMode.Steady);
            var saved = Run(saving, new UserRule { LikeMargin = null, Votes = 1, PickEvery = 100, Threshold = 0, SaveDistance = ranked[0].Distance, Budget = 10, MaxSteps = 1 });
            Assert.That(Votes(saving, ranked[0].Id), Is.EqualTo((1, 0, true)));
            Assert.That(saving.Records.Count(r => r.Saved), Is.EqualTo(1), "saved once, not again on the next screen");
            Assert.That(saved.Screens[0].Actions, Is.EqualTo(3), "a save, a thumbs up and a thumbs down");

            var reaching = Screen(SessionMode.Steady);
            var result = Run(reaching, new UserRule { LikeMargin = null, Votes = 1, PickEvery = 100, Threshold = ranked[0].Distance, SaveDistance = ranked[0].Distance, Budget = 10, MaxSteps = 5 });
            Assert.That(Votes(reaching, ranked[0].Id), Is.EqualTo((0, 0, true)));
            Assert.That(result.Reached, Is.True);
            Assert.That(result.Actions, Is.EqualTo(1));
            Assert.That(result.Steps, Is.EqualTo(0));
        }

        [Test]
        public void UserSecondsFollowTheKeystrokeLevelModel()
        {
            var session = Screen(SessionMode.Steady);
            var result = Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 40, MaxSteps = 2 });
            Assert.That(result.Steps, Is.EqualTo(2));
            // Five seeds, then the two offspring of each steady-state step.
            Assert.That(result.Screens.Select(s => s.NewTiles), Is.EqualTo(new[] { 5, 2, 2 }));
            Assert.That(result.TilesSeen, Is.EqualTo(9));
            double expected = 0;
            for (int i = 0; i < 3; i++)
            {
                int clicks = result.Screens[i].Actions + (i < 2 ? 1 : 0);
                int fresh = i == 0 ? 5 : 2;
                double screen = 1.35 + clicks * (1.1 + 0.2) + fresh * 1.0 + (5 - fresh) * 0.25;
                Assert.That(result.Screens[i].Seconds, Is.EqualTo(screen).Within(1e-9), $"screen {i}");
                expected += screen;
                Assert.That(result.Screens[i].TotalSeconds, Is.EqualTo(expected).Within(1e-9));
            }
            Assert.That(result.Screens[0].Actions, Is.EqualTo(4), "two ups and two downs on the first screen");
            Assert.That(result.UserSeconds, Is.EqualTo(expected).Within(1e-9));
        }

        [Test]
        public void ANoisyUserSometimesMisranksAndRepeatsItselfForASeed()
        {
            var ranked = Ranked();
            int[] Ups(double noise, int seed)
            {
                var session = Screen(SessionMode.Steady);
                Run(session, new UserRule { LikeMargin = null, Votes = 2, PickEvery = 100, Threshold = 0, SaveDistance = 0, Budget = 10, MaxSteps = 0, Noise = noise, NoiseSeed = seed });
                return session.Members.Where(m => m.Ups > 0).Select(m => m.Id).OrderBy(id => id).ToArray();
            }
            var exact = new[] { ranked[0].Id, ranked[1].Id }.OrderBy(id => id).ToArray();
            Assert.That(Enumerable.Range(1, 10).Select(seed => Ups(0, seed)), Has.All.EqualTo(exact), "no noise: the two closest, whatever the seed");
            var noisy = Enumerable.Range(1, 10).Select(seed => Ups(0.5, seed)).ToList();
            Assert.That(noisy.Count(u => !u.SequenceEqual(exact)), Is.GreaterThan(0), "a very noisy user misranks on some seeds");
            Assert.That(Enumerable.Range(1, 10).Select(seed => Ups(0.5, seed)), Is.EqualTo(noisy), "the same seed, the same votes");
        }

        [TestCase(SessionMode.Steady)]
        [TestCase(SessionMode.Baseline)]
        public void TheSameSeedGivesTheSameSession(SessionMode mode)
        {
            string Once()
            {
                var judge = new PreviewJudge();
                var settings = new EvolutionSettings { PopulationSize = 4, Strength = BreedingSchemes.DefaultStrength(mode), Mode = mode, RngSeed = 5 };
                var session = EvolutionSession.InMemory("simulated", settings, new[] { (Load("DiffuseLight"), "DiffuseLight") }, judge, new[] { Load("LightingExample") });
                var result = new SimulatedUser(Load(Target), judge, new UserRule { LikeMargin = null, Threshold = 0.01, SaveDistance = 0.01, Budget = 8, MaxSteps = 3, Noise = 0.03, NoiseSeed = 9 }).Run(session);
                return string.Join("\n", result.Screens.Select(s => $"{s.Step} {s.Actions} {s.TotalActions} {s.Best:R} {s.ClosestOnScreen:R} {s.TotalSeconds:R}"))
                    + $"\n{result.Stop} {result.BestId} {result.Best.ToText().Length}";
            }
            string first = Once();
            Assert.That(first.Split('\n').Length, Is.GreaterThan(2), "the session took steps");
            Assert.That(Once(), Is.EqualTo(first));
        }
    }
}
