using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Window;

namespace Polimi.ShaderEvo.Core.Tests.Window
{
    /// <summary>The window's refine: a tile's Refine button, the strip's picks, Undo during a refine, keeping and cancelling.</summary>
    public class RefineWindowModelTests
    {
        private static WindowModel Model(TempFolder temp)
        {
            var settings = new EvolutionSettings { PopulationSize = 6, Steady = { LookCheck = false } };
            return new WindowModel(EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph }));
        }

        [Test]
        public void ARefineFromATileToKeepingItsPick()
        {
            using var temp = new TempFolder("window-refine");
            var model = Model(temp);
            var tile = model.Session.Members[2].Id;
            Assert.That(model.CanRefine, Is.True);
            Assert.That(model.StripVariants(), Is.Empty);
            Assert.That(model.Refine(tile), Is.Not.Null);
            Assert.That(model.IsRefining, Is.True);
            Assert.That(model.CanRefine && model.CanBreed && model.IsEnabled(WindowAction.FinishRefine), Is.False, "no other refine, no breeding, nothing to keep yet");
            Assert.That(model.IsEnabled(WindowAction.CancelRefine) && model.IsEnabled(WindowAction.Undo), Is.True);
            Assert.That(model.StripText, Does.StartWith($"Refine #{tile}: round 1, 0 picks"));
            Assert.That(model.StripVariants()[0].ToText(), Is.EqualTo(model.Session.Member(tile).Document!.ToText()));
            Assert.That(model.PickVariant(7), Is.Null);
            Assert.That(model.Message, Does.Contain("variant 7"));
            model.PickVariant(2);
            model.PickVariant(3);
            Assert.That(model.Undo(), Is.Null, "Undo during a refine takes back a pick, not a step");
            Assert.That(model.Session.Refining!.Picks, Is.EqualTo(1));
            Assert.That(model.IsEnabled(WindowAction.FinishRefine), Is.True);
            var kept = model.FinishRefine()!;
            Assert.That(model.IsRefining, Is.False);
            Assert.That(model.Tile(kept.Added.Single()).State, Is.EqualTo(TileState.Queued), "the refined tile queues for its GPU preview");
            Assert.That(model.CanBreed, Is.True);
            model.Undo();
            Assert.That(model.Session.Members.Any(m => m.Id == tile), Is.True, "Undo after keeping brings the tile back");
        }

        [Test]
        public void CancellingChangesNothing()
        {
            using var temp = new TempFolder("window-refine-cancel");
            var model = Model(temp);
            var before = model.Session.Members.Select(m => m.Id).ToList();
            model.Refine(before[0]);
            model.PickVariant(4);
            model.CancelRefine();
            Assert.That(model.IsRefining, Is.False);
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(before));
        }
    }
}
