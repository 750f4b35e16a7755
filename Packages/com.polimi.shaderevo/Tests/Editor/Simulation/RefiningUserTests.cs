#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Refine;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Simulation
{
    /// <summary>The simulated user's opt-in refine: off by default; on, it refines a near tile, one action per pick, each strip a screen of new tiles.</summary>
    [TestFixture]
    public sealed class RefiningUserTests
    {
        private const string Seed = "github-daniel-ilett-shader-graph-basics-2022-3/FresnelHighlight.shadergraph";

        /// <summary>The seed with its constants moved: a target that differs from it in values only.</summary>
        private static GraphDocument Target(GraphDocument seed)
        {
            var box = ConstantBox.Of(seed, BlockLocks.None);
            var point = box.Origin.Select((x, i) => i % 2 == 0 ? System.Math.Min(1, x + 0.25) : System.Math.Max(0, x - 0.25)).ToArray();
            return box.At(point);
        }

        private static (EvolutionSession Session, SimulationResult Result, SimulatedUser User) Run(double refineWithin)
        {
            var seed = GraphDocument.Load(Corpus.PathOf(Seed));
            var judge = new PreviewJudge();
            var session = EvolutionSession.InMemory("refining", new EvolutionSettings { PopulationSize = 4, RngSeed = 2 }, new[] { (seed, "seed") }, judge);
            var user = new SimulatedUser(Target(seed), judge, new UserRule { Threshold = 0.005, SaveDistance = 0.005, Budget = 30, MaxSteps = 3, RefineWithin = refineWithin, RefineRounds = 6 });
            return (session, user.Run(session), user);
        }

        [Test]
        public void OffByDefaultTheUserNeverRefines()
        {
            Assert.That(new UserRule().RefineWithin, Is.EqualTo(0));
            var (session, result, _) = Run(0);
            Assert.That(session.Records.SelectMany(r => r.Operations).Any(o => o.StartsWith("refine of ")), Is.False);
            Assert.That(result.Screens.Count, Is.EqualTo(session.Step + 1), "one screen per step, no strips");
        }

        [Test]
        public void ANearTileIsRefinedOnePickPerStripAndTheKeptVariantIsCloser()
        {
            var (session, result, _) = Run(1.0);
            var screens = result.Screens.ToList();
            int first = screens.FindIndex(s => s.Strip);
            Assert.That(first, Is.GreaterThan(0), "strips were shown after a grid: " + result.Stop);
            int after = screens.FindIndex(first, s => !s.Strip);
            Assert.That(after, Is.GreaterThan(first), "the grid again after the refine");
            foreach (var (strip, i) in screens.Skip(first).Take(after - first).Select((s, i) => (s, i)))
            {
                Assert.That(strip.Actions, Is.EqualTo(first + i == after - 1 ? 2 : 1), "one pick per strip, and the last one's click to keep it");
                Assert.That(strip.NewTiles, Is.EqualTo(SequentialLineSearch.DefaultStripSize - 1), "every variant but the first is a new tile");
            }
            var kept = session.Records.Where(r => r.Operations.Count > 0 && r.Operations[0].StartsWith("refine of ")).ToList();
            Assert.That(kept, Is.Not.Empty, "the refine was kept");
            Assert.That(screens[after].ClosestOnScreen, Is.LessThan(screens[first - 1].ClosestOnScreen), "the kept variant took the refined tile's place, closer to the target");
            Assert.That(result.Actions, Is.EqualTo(screens.Sum(s => s.Actions)), "every open, pick and close is an action on some screen");
            Assert.That(result.TilesSeen, Is.EqualTo(screens.Sum(s => s.NewTiles)), "the strips' variants count among the tiles seen");
        }
    }
}
