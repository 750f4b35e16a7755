#nullable enable
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Refine;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Refine
{
    /// <summary>Refine in a session on disk: strips of constant changes only, kept in the session file, undone, finished and cancelled.</summary>
    [TestFixture]
    public sealed class RefineSessionTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";

        private static EvolutionSession NewSession(TempFolder temp, string name = "session", params string[] locks)
        {
            var settings = new EvolutionSettings { PopulationSize = 5, RngSeed = 3 };
            settings.Steady.Locks = locks;
            return EvolutionSession.Create(temp[name], settings, new[] { Corpus.PathOf(Hologram) });
        }

        private static string PopulationFile(EvolutionSession session) => File.ReadAllText(Path.Combine(session.Folder, "population.json"));

        [Test]
        public void ARoundChangesOnlyConstantsAndVariantOneIsTheTile()
        {
            using var temp = new TempFolder("refine");
            var session = NewSession(temp);
            var tile = session.Members[1];
            var refine = session.StartRefine(tile.Id);
            Assert.That(refine.Current.Points.Count, Is.EqualTo(SequentialLineSearch.DefaultStripSize));
            var validator = new GraphValidator(NodeCatalog.Default);
            for (int round = 0; round < 3; round++)
            {
                var strip = session.RefineStrip();
                Assert.That(strip[0].ToText(), Is.EqualTo(round == 0 ? tile.Document!.ToText() : strip[0].ToText()), "variant 1 of the first strip is the tile itself");
                foreach (var variant in strip)
                {
                    Assert.That(GraphStructure.WithoutConstants(variant), Is.EqualTo(GraphStructure.WithoutConstants(tile.Document!)), "only constants move");
                    Assert.That(validator.IsValid(variant), Is.True);
                }
                Assert.That(strip.Skip(1).Select(v => v.ToText()).Distinct().Count(), Is.EqualTo(strip.Count - 1), "the other variants differ from each other");
                Assert.That(strip.Skip(1).All(v => v.ToText() != strip[0].ToText()), Is.True, "and from variant 1");
                for (int v = 1; v <= strip.Count; v++)
                    Assert.That(File.ReadAllText(session.StripFileOf(v)), Is.EqualTo(strip[v - 1].ToText()), "the strip's files are written");
                session.PickVariant(3);
            }
        }

        [Test]
        public void LockedBlocksKeepTheirConstantsInEveryVariant()
        {
            using var temp = new TempFolder("refine-locks");
            var blocks = new GenomeView(GraphDocument.Load(Corpus.PathOf(Hologram))).Blocks.Select(b => b.ShortName).ToList();
            var session = NewSession(temp, "session", blocks.Where(b => b != "Emission").ToArray());
            var tile = session.Members[0];
            session.StartRefine(tile.Id);
            var box = session.RefineBox();
            Assert.That(box.Dimensions, Is.GreaterThan(0));
            var unlocked = ConstantBox.Of(tile.Document!, BlockLocks.None);
            Assert.That(box.Dimensions, Is.LessThan(unlocked.Dimensions), "locked blocks' constants are not in the box");
        }

        [Test]
        public void TheRefineIsKeptInTheSessionFileAndReopensToTheSameStrip()
        {
            using var temp = new TempFolder("refine-reopen");
            var session = NewSession(temp);
            string before = PopulationFile(session);
            Assert.That(before, Does.Not.Contain("\"refine\""), "no refine, no member in the file");
            session.StartRefine(session.Members[2].Id);
            session.PickVariant(4);
            session.PickVariant(2);
            var reopened = EvolutionSession.Open(session.Folder);
            Assert.That(reopened.Refining, Is.Not.Null);
            Assert.That(reopened.Refining!.Rounds.Select(r => r.Pick), Is.EqualTo(session.Refining!.Rounds.Select(r => r.Pick)));
            Assert.That(reopened.RefineStrip().Select(v => v.ToText()), Is.EqualTo(session.RefineStrip().Select(v => v.ToText())));
            // The same picks after reopening give the same next strip: the model is refitted exactly.
            var next = reopened.PickVariant(5);
            var again = session.Refining!.Pick(5);
            Assert.That(next.Current.Points, Is.EqualTo(again.Current.Points));
        }

        [Test]
        public void UndoingAPickShowsItsStripAgainAndTheSamePickGivesTheSameNextStrip()
        {
            using var temp = new TempFolder("refine-undo");
            var session = NewSession(temp);
            session.StartRefine(session.Members[1].Id);
            var first = session.PickVariant(2);
            var shownAfterFirst = session.RefineStrip().Select(v => v.ToText()).ToList();
            var second = session.PickVariant(5);
            Assert.That(second.Picks, Is.EqualTo(2));
            var undone = session.UndoPick();
            Assert.That(undone!.Picks, Is.EqualTo(1));
            Assert.That(undone.Current.Points, Is.EqualTo(first.Current.Points), "the strip shown before the undone pick");
            Assert.That(undone.Current.Pick, Is.Null);
            Assert.That(session.RefineStrip().Select(v => v.ToText()), Is.EqualTo(shownAfterFirst));
            Assert.That(File.ReadAllText(session.StripFileOf(1)), Is.EqualTo(shownAfterFirst[0]), "the strip's files follow the undo");
            Assert.That(session.PickVariant(5).Current.Points, Is.EqualTo(second.Current.Points), "the same pick again: the same next strip");
            session.UndoPick();
            session.UndoPick();
            Assert.That(session.UndoPick(), Is.Null, "undoing every pick, then the start, closes the refine");
            Assert.That(session.Refining, Is.Null);
            Assert.That(Directory.Exists(Path.Combine(session.Folder, "refine")), Is.False, "and removes the strip's files");
        }

        [Test]
        public void FinishingPutsThePickedVariantInTheTilesPlaceAsItsChildAndAnUndoBringsTheTileBack()
        {
            using var temp = new TempFolder("refine-finish");
            var session = NewSession(temp);
            var tile = session.Members[3];
            var order = session.Members.Select(m => m.Id).ToList();
            session.StartRefine(tile.Id);
            Assert.That(() => session.Breed(), Throws.TypeOf<EvolutionException>().With.Message.Contains("refine"), "no breeding while refining");
            Assert.That(() => session.FinishRefine(), Throws.TypeOf<EvolutionException>().With.Message.Contains("pick a variant"));
            session.PickVariant(4);
            var picked = session.Refining!.LastPicked!;
            var expected = session.RefineBox().At(picked).ToText();
            var outcome = session.FinishRefine();
            Assert.That(session.Refining, Is.Null);
            var child = session.Member(outcome.Added.Single());
            Assert.That(outcome.Removed, Is.EqualTo(new[] { tile.Id }));
            Assert.That(child.Parents, Is.EqualTo(new[] { tile.Id }));
            Assert.That(child.Document!.ToText(), Is.EqualTo(expected), "the last picked variant");
            Assert.That(session.Members.Select(m => m.Id), Is.EqualTo(order.Select(id => id == tile.Id ? child.Id : id)), "in the tile's place");
            Assert.That(child.Operations[0], Does.StartWith($"refine of #{tile.Id}: 1 pick"));
            var reopened = EvolutionSession.Open(session.Folder);
            Assert.That(reopened.Member(child.Id).Document!.ToText(), Is.EqualTo(expected));
            reopened.Undo();
            Assert.That(reopened.Members.Select(m => m.Id), Is.EqualTo(order), "an undo of the finish brings the tile back");
        }

        [Test]
        public void CancellingLeavesThePopulationAsItWas()
        {
            using var temp = new TempFolder("refine-cancel");
            var session = NewSession(temp);
            var members = session.Members.Select(m => m.Document!.ToText()).ToList();
            session.StartRefine(session.Members[0].Id);
            session.PickVariant(5);
            Assert.That(() => session.StartRefine(session.Members[1].Id), Throws.TypeOf<EvolutionException>());
            session.CancelRefine();
            Assert.That(session.Refining, Is.Null);
            Assert.That(session.Members.Select(m => m.Document!.ToText()), Is.EqualTo(members));
            Assert.That(PopulationFile(session), Does.Not.Contain("\"refine\""));
            session.Breed();
        }

        [Test]
        public void ADamagedRefineIsALocatedErrorAndCanBeCancelled()
        {
            using var temp = new TempFolder("refine-damaged");
            var session = NewSession(temp);
            session.StartRefine(session.Members[1].Id);
            string file = Path.Combine(session.Folder, "population.json");
            var root = Newtonsoft.Json.Linq.JObject.Parse(File.ReadAllText(file));
            var points = (Newtonsoft.Json.Linq.JArray)root["refine"]!["rounds"]![0]!["points"]!;
            var outside = (Newtonsoft.Json.Linq.JObject)root.DeepClone();
            ((Newtonsoft.Json.Linq.JArray)outside["refine"]!["rounds"]![0]!["points"]![2]!)[0] = 1.5;
            File.WriteAllText(file, outside.ToString());
            Assert.That(() => EvolutionSession.Open(session.Folder), Throws.TypeOf<EvolutionException>().With.Message.Contains("refine.rounds[0]").And.Message.Contains("unit box"));
            // One coordinate fewer in every point: the file reads, but its strip is not of the tile's box.
            foreach (var point in points) ((Newtonsoft.Json.Linq.JArray)point).RemoveAt(((Newtonsoft.Json.Linq.JArray)point).Count - 1);
            File.WriteAllText(file, root.ToString());
            var reopened = EvolutionSession.Open(session.Folder);
            Assert.That(() => reopened.RefineStrip(), Throws.TypeOf<EvolutionException>().With.Message.Contains("population.json: refine.rounds").And.Message.Contains("constants to refine"));
            reopened.CancelRefine();
            Assert.That(reopened.Refining, Is.Null);
        }
    }
}
