#nullable enable
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Session
{
    /// <summary>A damaged population file or session folder gives a located error, never a crash.</summary>
    [TestFixture]
    public sealed class SessionFileTests
    {
        private static string MakeSession(TempFolder temp)
        {
            var session = EvolutionSession.Create(temp["session"], new EvolutionSettings { PopulationSize = 4, RngSeed = 2 }, new[] { Corpus.SeedGraph });
            session.Breed();
            return session.Folder;
        }

        private static string Damage(string folder, string from, string to)
        {
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            string text = File.ReadAllText(path);
            Assert.That(text, Does.Contain(from), "the damage applies");
            File.WriteAllText(path, text.Replace(from, to));
            return Assert.Throws<EvolutionException>(() => EvolutionSession.Open(folder))!.Message;
        }

        [TestCase("\"step\": 1,", "\"step\": 1", "population.json:", "step: expected valid JSON: After parsing a value an unexpected character")]
        [TestCase("\"step\": 1,", "\"step\": 1,\n    \"step\": 2,", "population.json:", "step: expected valid JSON: Property with the name 'step' already exists")]
        [TestCase("\"version\": 5,", "\"version\": 7,", "version: expected 1 to 5", "found 7")]
        [TestCase("\"locks\": []", "\"locks\": 3", "settings.locks: expected an array", "")]
        [TestCase("\"selection\": \"start\"", "\"selection\": \"luck\"", "steps[0].selection: expected start, user, tournament or like", "luck")]
        [TestCase("\"mode\": \"steady\"", "\"mode\": \"fast\"", "settings.mode: expected steady or baseline", "found fast")]
        [TestCase("\"strength\": \"medium\"", "\"strength\": \"huge\"", "settings.strength: expected low, medium or high", "huge")]
        [TestCase("\"rng\": \"", "\"rng\": \"zz", "rng: expected 64 hexadecimal digits", "")]
        [TestCase("\"populationSize\": 4", "\"populationSize\": 2", "settings: population size must be at least", "")]
        [TestCase("\"members\": [\n        ", "\"members\": [\n        999,\n        ", "members[0]: expected the id of a recorded individual, found 999", "")]
        [TestCase("\"born\": 0,", "\"born\": \"zero\",", "individuals[0].born: expected an integer, found a string", "")]
        [TestCase("\"born\": 0,", "\"born\": 99999999999,", "individuals[0].born: expected an integer, found the number 99999999999", "")]
        [TestCase("\"born\": 0,", "\"born\": 0.5,", "individuals[0].born: expected an integer, found the number 0.5", "")]
        [TestCase("\"expansionProbability\": 0.5,", "\"expansionProbability\": NaN,", "settings.expansionProbability: expected a finite number, found the number NaN", "")]
        [TestCase("\"expansionProbability\": 0.5,", "\"expansionProbability\": \"0.5\",", "settings.expansionProbability: expected a finite number, found a string", "")]
        [TestCase("\"rng\": \"", "\"rng\": \"2024-01-01T00:00:00Z", "rng: expected 64 hexadecimal digits", "")]
        public void DamagedPopulationFilesAreLocatedErrors(string from, string to, string expected, string alsoExpected)
        {
            using var temp = new TempFolder("damaged");
            string message = Damage(MakeSession(temp), from, to);
            Assert.That(message, Does.Contain("population.json"));
            Assert.That(message, Does.Contain(expected));
            Assert.That(message, Does.Contain(alsoExpected));
        }

        [Test]
        public void LocatedErrorsGiveLineAndColumn()
        {
            using var temp = new TempFolder("damaged");
            string message = Damage(MakeSession(temp), "\"ups\": 0,", "\"ups\": true,");
            Assert.That(message, Does.Match(@"population\.json:\d+:\d+: individuals\[0\]\.ups: expected an integer, found true"));
        }

        [TestCase(0.5, "expected valid JSON: ")]
        [TestCase(0.0, "expected a ShaderEvo session file, found an empty file")]
        public void ATruncatedFileIsALocatedError(double kept, string expected)
        {
            using var temp = new TempFolder("damaged");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            string text = File.ReadAllText(path);
            File.WriteAllText(path, text.Substring(0, (int)(text.Length * kept)));
            string message = Assert.Throws<EvolutionException>(() => EvolutionSession.Open(folder))!.Message;
            Assert.That(message, Does.StartWith(path + " is damaged: " + path));
            Assert.That(message, Does.Contain(expected));
            if (kept > 0) Assert.That(message, Does.Match(@"population\.json:\d+:\d+: "), "the line and column where the text stops");
        }

        [Test]
        public void TextAfterTheSessionIsALocatedError()
        {
            using var temp = new TempFolder("damaged");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            File.AppendAllText(path, "{}\n");
            string message = Assert.Throws<EvolutionException>(() => EvolutionSession.Open(folder))!.Message;
            Assert.That(message, Does.Match(@"population\.json:\d+:\d+: expected valid JSON: Additional text encountered after finished reading JSON content"));
        }

        [Test]
        public void AMissingMemberFileIsADamagedSession()
        {
            using var temp = new TempFolder("damaged");
            string folder = MakeSession(temp);
            var session = EvolutionSession.Open(folder);
            File.Delete(session.FileOf(session.Members[1].Id));
            var e = Assert.Throws<EvolutionException>(() => EvolutionSession.Open(folder))!;
            Assert.That(e.Message, Does.Contain($"the graph of member #{session.Members[1].Id}").And.Contain("is missing"));
        }

        [Test]
        public void ABrokenMemberGraphNamesTheFile()
        {
            using var temp = new TempFolder("damaged");
            string folder = MakeSession(temp);
            var session = EvolutionSession.Open(folder);
            File.WriteAllText(session.FileOf(session.Members[0].Id), "{ \"m_SGVersion\": ");
            var e = Assert.Throws<EvolutionException>(() => EvolutionSession.Open(folder))!;
            Assert.That(e.Message, Does.Contain("damaged").And.Contain(SessionStore.FileName(session.Members[0].Id)));
        }

        [Test]
        public void AVersion1FileOpensWithNoLocksAndNoStepLog()
        {
            using var temp = new TempFolder("session");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            var json = (JsonObject)JsonParser.ParseValue(new JsonSource(File.ReadAllText(path), path), 0, File.ReadAllText(path).Length, "a session");
            json.Set("version", JsonNumber.FromInteger(1));
            json.Remove("steps");
            ((JsonObject)json["settings"]!).Remove("locks");
            File.WriteAllText(path, JsonPrinter.Print(json, 0, "\n") + "\n");
            var session = EvolutionSession.Open(folder);
            Assert.That(session.Settings.Steady.Locks, Is.Empty);
            Assert.That(session.Steps, Is.Empty);
            session.Breed();
            Assert.That(File.ReadAllText(path), Does.Contain($"\"version\": {SessionFile.Version},"), "written back in the current version");
            Assert.That(EvolutionSession.Open(folder).Steps.Single().Step, Is.EqualTo(2), "the log starts with the first step after the upgrade");
        }

        [Test]
        public void AVersion2FileKeepsBreedingWithoutThePreviewCheck()
        {
            using var temp = new TempFolder("session");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            var json = (JsonObject)JsonParser.ParseValue(new JsonSource(File.ReadAllText(path), path), 0, File.ReadAllText(path).Length, "a session");
            json.Set("version", JsonNumber.FromInteger(2));
            foreach (var name in new[] { "lookCheck", "lookAlikeDistance", "flatSpread" }) Assert.That(((JsonObject)json["settings"]!).Remove(name), Is.True);
            File.WriteAllText(path, JsonPrinter.Print(json, 0, "\n") + "\n");
            var settings = EvolutionSession.Open(folder).Settings;
            Assert.That(settings.Steady.LookCheck, Is.False, "a session started before the check breeds as it did");
            Assert.That(settings.Steady.LookAlikeDistance, Is.EqualTo(0.01));
            Assert.That(settings.Steady.FlatSpread, Is.EqualTo(2.0));
        }

        [Test]
        public void AVersion3FileIsASteadySession()
        {
            using var temp = new TempFolder("session");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            var json = (JsonObject)JsonParser.ParseValue(new JsonSource(File.ReadAllText(path), path), 0, File.ReadAllText(path).Length, "a session");
            json.Set("version", JsonNumber.FromInteger(3));
            Assert.That(((JsonObject)json["settings"]!).Remove("mode"), Is.True);
            Assert.That(json.Remove("ranges"), Is.True);
            File.WriteAllText(path, JsonPrinter.Print(json, 0, "\n") + "\n");
            var session = EvolutionSession.Open(folder);
            Assert.That(session.Settings.Mode, Is.EqualTo(SessionMode.Steady), "a session from before the mode ran the steady state");
            Assert.That(session.Breed().Added.Count, Is.EqualTo(2), "and goes on breeding steady-state steps");
            Assert.That(File.ReadAllText(path), Does.Contain("\"mode\": \"steady\","), "written back with its mode");
        }

        [Test]
        public void TheFileReadsBackToTheSameText()
        {
            using var temp = new TempFolder("session");
            string folder = MakeSession(temp);
            string path = Path.Combine(folder, SessionStore.PopulationFileName);
            string text = File.ReadAllText(path);
            Assert.That(SessionFile.Write(SessionFile.Read(text, path)), Is.EqualTo(text));
        }
    }
}
