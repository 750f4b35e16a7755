#nullable enable
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Session
{
    /// <summary>"More like this": a step whose every offspring is a distinct mutated copy of one tile, logged and undoable like any other.</summary>
    [TestFixture]
    public sealed class MoreLikeThisTests
    {
        private static EvolutionSettings Settings(int seed = 5) => new EvolutionSettings { PopulationSize = 8, RngSeed = seed };

        private static EvolutionSession New(TempFolder temp, string name = "session", EvolutionSettings? settings = null) =>
            EvolutionSession.Create(temp[name], settings ?? Settings(), new[] { Corpus.SeedGraph });

        [Test]
        public void MoreLikeThisMakesDistinctVariantsOfItsTileOnly()
        {
            using var temp = new TempFolder("like");
            var session = New(temp);
            session.Breed();
            int liked = session.Members[3].Id;
            session.SaveElite(session.Members[5].Id, temp["Assets"]);
            int elite = session.Members[5].Id;
            var before = session.Members.Select(m => (m.Id, m.Fingerprint)).ToList();
            var outcome = session.BreedLike(liked);

            Assert.That(outcome.Liked, Is.True);
            Assert.That(outcome.Parents, Is.EqualTo(new[] { liked }));
            Assert.That(outcome.Added.Count, Is.EqualTo(6), "population - 2 by default: 8 members, the liked one and the elite stay");
            Assert.That(outcome.Removed, Does.Not.Contain(liked).And.Not.Contain(elite));
            var added = outcome.Added.Select(session.Member).ToList();
            Assert.That(added.All(a => a.Parents.SequenceEqual(new[] { liked })), Is.True, "each offspring's parents are the tile alone");
            Assert.That(added.All(a => a.Operations[0] == $"clone of #{liked}" && a.Operations.Count > 1), Is.True, "a copy, then mutated: no crossover");
            var prints = added.Select(a => a.Fingerprint).ToList();
            Assert.That(prints.Distinct().Count(), Is.EqualTo(prints.Count), "the offspring differ from each other");
            Assert.That(prints.Intersect(before.Select(b => b.Fingerprint)), Is.Empty, "and from the tile and every member");
            Assert.That(session.Member(liked), Is.Not.Null);
            Assert.That(session.Members.Count, Is.EqualTo(8));
        }

        [Test]
        public void TheCountIsTheSettingCappedByTheMembersThatMayGo()
        {
            using var temp = new TempFolder("like");
            var settings = Settings();
            settings.Steady.LikeOffspring = 3;
            var session = New(temp, settings: settings);
            Assert.That(session.BreedLike(2).Added.Count, Is.EqualTo(3));
            foreach (var id in session.Members.Where(m => m.Id != 2).Take(4).Select(m => m.Id).ToList()) session.SaveElite(id, temp["Assets"]);
            var outcome = session.BreedLike(2, s => s.Steady.LikeOffspring = null);
            Assert.That(outcome.Added.Count, Is.EqualTo(3), "8 members: the liked one and 4 elites stay, so 3 may go");
            var error = Assert.Throws<EvolutionException>(() => session.BreedLike(2, s => s.Steady.LikeOffspring = 7))!;
            Assert.That(error.Message, Does.Contain("between 1 and population size - 2 = 6"));
        }

        [Test]
        public void UndoAndReopenReproduceItsBytes()
        {
            using var temp = new TempFolder("like");
            var straight = New(temp, "straight");
            var reopened = New(temp, "reopened");
            foreach (var session in new[] { straight, reopened }) session.Rate(3, Vote.Up);
            reopened = EvolutionSession.Open(reopened.Folder);
            foreach (var session in new[] { straight, reopened }) session.BreedLike(3);
            Assert.That(TempFolder.Difference(TempFolder.Snapshot(straight.Folder), TempFolder.Snapshot(reopened.Folder)), Is.Null,
                "the same seed and actions give the same bytes, reopened between them or not");
            var log = File.ReadAllText(Path.Combine(straight.Folder, "population.json"));
            Assert.That(log, Does.Contain("\"selection\": \"like\""), "the step is logged as a \"more like this\"");
            Assert.That(EvolutionSession.Open(straight.Folder).Steps.Last().Liked, Is.True, "and reads back as one");

            var beforeStep = TempFolder.Snapshot(Path.Combine(straight.Folder, "population"));
            var members = straight.Members.Select(m => (m.Id, m.Ups, m.Downs)).ToList();
            straight.BreedLike(straight.Members[6].Id);
            straight.Undo();
            Assert.That(TempFolder.Difference(beforeStep, TempFolder.Snapshot(Path.Combine(straight.Folder, "population"))), Is.Null, "undo restores the members' files");
            Assert.That(straight.Members.Select(m => (m.Id, m.Ups, m.Downs)), Is.EqualTo(members));
            Assert.That(EvolutionSession.Open(straight.Folder).Members.Select(m => m.Id), Is.EqualTo(members.Select(m => m.Id)));
        }

        [Test]
        public void TheBaselineRejectsItWithAClearError()
        {
            using var temp = new TempFolder("like");
            var session = New(temp, settings: new EvolutionSettings { PopulationSize = 6, Mode = SessionMode.Baseline, Strength = Polimi.ShaderEvo.Core.Operators.MutationStrength.Low });
            var error = Assert.Throws<EvolutionException>(() => session.BreedLike(2))!;
            Assert.That(error.Message, Does.Contain("steady-state step").And.Contain("baseline"));
            Assert.That(session.Step, Is.EqualTo(0));
        }

        [Test]
        public void DefaultSettingsWriteNoneOfTheNewFieldsAndOldFilesLoad()
        {
            using var temp = new TempFolder("like");
            // What a file without the fields means: the settings before they existed.
            var before = Settings();
            before.Steady.LookAlike = LookAlikeMeasure.TileDistance;
            before.Steady.Screen = null;
            var session = New(temp, settings: before);
            session.Breed();
            string text = File.ReadAllText(Path.Combine(session.Folder, "population.json"));
            foreach (var field in new[] { "replacement", "likeOffspring", "lookAlikeMeasure", "localLookAlike", "\"like\"", "\"screen\"" })
                Assert.That(text, Does.Not.Contain(field), "a session using none of them keeps its bytes");
            string defaults = File.ReadAllText(Path.Combine(New(temp, "defaults").Folder, "population.json"));
            Assert.That(defaults, Does.Contain("\"lookAlikeMeasure\": \"local\"").And.Contain("\"screen\": 4"), "today's defaults are written, so the file means the same to every version");
            var settings = Settings();
            settings.Steady.Replacement = ReplacementRule.Worst;
            settings.Steady.LikeOffspring = 4;
            settings.Steady.LookAlike = LookAlikeMeasure.LargestLocalChange;
            settings.Steady.LocalLookAlike = 6.5;
            var set = EvolutionSession.Open(New(temp, "set", settings).Folder).Settings.Steady;
            Assert.That((set.Replacement, set.LikeOffspring, set.LookAlike, set.LocalLookAlike), Is.EqualTo((ReplacementRule.Worst, (int?)4, LookAlikeMeasure.LargestLocalChange, 6.5)));
            string file = Path.Combine(session.Folder, "population.json");
            File.WriteAllText(file, File.ReadAllText(file).Replace("\"rngSeed\": 5", "\"rngSeed\": 5,\n    \"replacement\": \"best\""));
            var error = Assert.Throws<EvolutionException>(() => EvolutionSession.Open(session.Folder))!;
            Assert.That(error.Message, Does.Contain("settings.replacement").And.Contain("expected random or worst"));
        }
    }
}
