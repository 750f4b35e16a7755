using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>init</c>, <c>list</c>, <c>rate</c>, <c>breed</c>, <c>save</c>, <c>undo</c>, <c>lineage</c> and <c>demo</c>, as a user runs them.</summary>
    [TestFixture]
    public sealed class SessionCommandTests
    {
        private string folder = "";

        private string Session => Path.Combine(folder, "session");

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-session-cli-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        private void Init(params string[] more) => CliRunner.Ok(new[] { "init", Session, "--seed", Corpus.SeedGraph, "--population", "6", "--rng", "4" }.Concat(more).ToArray());

        [Test]
        public void ASessionFromTheCommandLine()
        {
            Init("--strength", "high", "--tournament", "2");
            var list = JsonParse(CliRunner.Ok("list", Session, "--json").Out);
            var individuals = (JsonArray)list["individuals"]!;
            Assert.That(individuals.Count, Is.EqualTo(6));
            foreach (var member in individuals.Items.Cast<JsonObject>())
                foreach (var key in new[] { "id", "file", "score", "saved", "parents", "born", "operations" })
                    Assert.That(member[key], Is.Not.Null, key);
            Assert.That(((JsonObject)list["settings"]!)["strength"]!.ToString(), Is.EqualTo("\"high\""));

            Assert.That(CliRunner.Ok("rate", Session, "2", "up").Out.Trim(), Is.EqualTo("#2: score 1"));
            CliRunner.Ok("rate", Session, "#2", "up");
            CliRunner.Ok("rate", Session, "3", "down");
            var step = JsonParse(CliRunner.Ok("breed", Session, "--parents", "2,3", "--json").Out);
            Assert.That(step["selection"]!.ToString(), Is.EqualTo("\"user\""));
            Assert.That(((JsonArray)step["added"]!).Count, Is.EqualTo(2));
            var removed = ((JsonArray)step["removed"]!).Items.Select(x => x.ToString()).ToList();
            Assert.That(removed, Does.Not.Contain("2").And.Not.Contain("3"));

            var text = CliRunner.Ok("breed", Session, "--offspring", "1", "--mutations", "3", "--no-expand").Out;
            Assert.That(text, Does.StartWith("step 2: parents #"));
            Assert.That(text, Does.Contain("(tournament)").And.Contain("added #9"));
            Assert.That(JsonParse(CliRunner.Ok("list", Session, "--json").Out)["individuals"] is JsonArray after && after.Count == 6, Is.True, "the size stays");
            Assert.That(((JsonObject)JsonParse(CliRunner.Ok("list", Session, "--json").Out)["settings"]!)["offspringPerStep"]!.ToString(), Is.EqualTo("2"), "overrides are for one step");

            string saved = CliRunner.Ok("save", Session, "9", "--to", Path.Combine(folder, "Assets")).Out;
            Assert.That(saved, Does.Contain("ShaderEvo 0009.shadergraph"));
            Assert.That(CliRunner.LastLine(CliRunner.Ok("check", Path.Combine(folder, "Assets")).Out), Is.EqualTo("check: 1 files, 1 valid, 0 invalid, 0 unreadable"));

            Assert.That(CliRunner.Fails("undo", Session), Does.Contain("cannot undo step 2").And.Contain("saved elite"));
            CliRunner.Ok("breed", Session);
            Assert.That(CliRunner.Ok("undo", Session).Out, Does.StartWith("undid step 3"));

            string lineage = CliRunner.Ok("lineage", Session, "9").Out;
            Assert.That(lineage, Does.StartWith("#9 (born in step 2, score 0, saved)"));
            Assert.That(lineage, Does.Contain("crossover of #").And.Contain("#1 (born in step 0"));
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("population/individual-0009.shadergraph"));
            Assert.That(CliRunner.LastLine(CliRunner.Ok("check", Path.Combine(Session, "population")).Out), Is.EqualTo("check: 6 files, 6 valid, 0 invalid, 0 unreadable"));
        }

        [Test]
        public void ScreeningFromTheCommandLine()
        {
            Init();
            var list = JsonParse(CliRunner.Ok("list", Session, "--json").Out);
            var screening = (JsonObject)list["screening"]!;
            Assert.That(screening["on"]!.ToString(), Is.EqualTo("true"));
            Assert.That(screening["candidates"]!.ToString(), Is.EqualTo("4"));
            Assert.That(screening["accuracy"]!.ToString(), Is.EqualTo("null"), "no votes yet");
            Assert.That(screening["screensNextStep"]!.ToString(), Is.EqualTo("false"));
            Assert.That(((JsonObject)list["settings"]!)["screen"]!.ToString(), Is.EqualTo("4"), "on by default, at K = 4");
            CliRunner.Ok("rate", Session, "2", "up");
            Assert.That(((JsonObject)JsonParse(CliRunner.Ok("list", Session, "--json").Out)["screening"]!)["preferences"]!.ToString(), Is.EqualTo("5"), "#2 beats the five others");
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("screening 4 candidates per offspring: too few votes yet"));
            CliRunner.Ok("breed", Session, "--screen", "off");
            Assert.That(((JsonObject)JsonParse(CliRunner.Ok("list", Session, "--json").Out)["screening"]!)["on"]!.ToString(), Is.EqualTo("true"), "an override is for one step");
            Assert.That(CliRunner.Fails("breed", Session, "--screen", "1"), Does.Contain("the screen breeds 2 to 16 candidates per offspring, or is off (is 1)"));
            Assert.That(CliRunner.Fails("breed", Session, "--screen", "many"), Does.Contain("--screen many: expected a number of candidates per offspring (2 to 16) or off"));
        }

        [Test]
        public void WithoutScreeningTheSettingsSayNothingOfIt()
        {
            Init("--screen", "off");
            var list = JsonParse(CliRunner.Ok("list", Session, "--json").Out);
            Assert.That(((JsonObject)list["settings"]!)["screen"], Is.Null, "the setting is written only when on, so files from before it existed read as off");
            Assert.That(((JsonObject)list["screening"]!)["on"]!.ToString(), Is.EqualTo("false"));
            Assert.That(File.ReadAllText(Path.Combine(Session, "population.json")), Does.Not.Contain("\"screen\""));
        }

        [Test]
        public void ABaselineSessionFromTheCommandLine()
        {
            Init("--mode", "baseline");
            var settings = (JsonObject)JsonParse(CliRunner.Ok("list", Session, "--json").Out)["settings"]!;
            Assert.That(settings["mode"]!.ToString(), Is.EqualTo("\"baseline\""));
            Assert.That(settings["strength"]!.ToString(), Is.EqualTo("\"low\""), "the baseline's strength unless told: the original's default, Low");
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("6 members, baseline mode"));
            Assert.That(settings["screen"], Is.Null, "the baseline has no pre-screen");
            Assert.That(CliRunner.Fails("breed", Session, "--screen", "4"), Does.Contain("--screen 4: the baseline mode has no pre-screen of offspring"));
            CliRunner.Ok("rate", Session, "3", "up");
            CliRunner.Ok("rate", Session, "5", "up");

            var step = JsonParse(CliRunner.Ok("breed", Session, "--json").Out);
            Assert.That(step["selection"]!.ToString(), Is.EqualTo("\"marks\""));
            Assert.That(((JsonArray)step["parents"]!).Items.Select(p => p.ToString()), Is.EqualTo(new[] { "3", "5" }), "the thumbs up are the marks");
            Assert.That(((JsonArray)step["removed"]!).Items.Select(p => p.ToString()), Is.EqualTo(new[] { "1", "2", "3", "4", "5", "6" }), "the whole population is replaced");
            var added = ((JsonArray)step["added"]!).Items.Cast<JsonObject>().ToList();
            Assert.That(added.Count, Is.EqualTo(6));
            foreach (var child in added)
                Assert.That(((JsonArray)child["parents"]!).Items.Select(p => p.ToString()).OrderBy(p => p), Is.EqualTo(new[] { "3", "5" }));
            Assert.That(Directory.GetFiles(Path.Combine(Session, "population"), "*.shadergraph").Select(Path.GetFileName),
                Is.EquivalentTo(Enumerable.Range(7, 6).Select(id => $"individual-{id:D4}.shadergraph")), "the new generation's graphs, and no other");

            string text = CliRunner.Ok("breed", Session, "--parents", "8").Out;
            Assert.That(text, Does.StartWith("step 2: baseline generation from #8 (chosen)"));
            Assert.That(CliRunner.Ok("breed", Session).Out, Does.StartWith("step 3: baseline generation, none marked: a fresh population"));
            Assert.That(CliRunner.Ok("undo", Session).Out, Does.StartWith("undid step 3"));
            Assert.That(CliRunner.Fails("breed", Session, "--parents", "2"), Does.Contain("#2 is not in the population"));
            Assert.That(CliRunner.Fails("init", Path.Combine(folder, "other"), "--random", "--mode", "baseline"), Does.Contain("the baseline mode starts from seed graphs"));
            Assert.That(CliRunner.Fails("init", Path.Combine(folder, "other"), "--seed", Corpus.SeedGraph, "--mode", "fast"), Does.Contain("fast"));
        }

        [Test]
        public void ARandomStart()
        {
            CliRunner.Ok("init", Session, "--random", "--unlit", "--target", "builtin", "--population", "4");
            var individuals = (JsonArray)JsonParse(CliRunner.Ok("list", Session, "--json").Out)["individuals"]!;
            Assert.That(individuals.Items.Cast<JsonObject>().All(i => i["operations"]!.ToString().Contains("random unlit Built-in graph")), Is.True);
        }

        [Test]
        public void EveryErrorIsAClearMessageAndANonZeroExit()
        {
            string none = Path.Combine(folder, "none");
            Assert.That(CliRunner.Fails("list", none), Does.Contain("no such session folder"));
            Assert.That(CliRunner.Fails("init", Session), Does.Contain("give either --seed FILE... or --random"));
            Assert.That(CliRunner.Fails("init", Session, "--random", "--seed", Corpus.SeedGraph), Does.Contain("give either"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Path.Combine(folder, "missing.shadergraph")), Does.Contain("no such file"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--unlit"), Does.Contain("only apply to --random"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--population", "2"), Does.Contain("population size must be at least"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--expand", "1.5"), Does.Contain("expansion probability must be between 0 and 1"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--expand", "0.5", "--no-expand"), Does.Contain("not both"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--strength", "huge"), Does.Contain("huge"));
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph, "--tournament", "0"), Does.Contain("tournament size must be between 1 and"));
            Assert.That(Directory.Exists(Session), Is.False, "no refused init leaves a folder");

            Init();
            Assert.That(CliRunner.Fails("init", Session, "--seed", Corpus.SeedGraph), Does.Contain("already holds files"));
            Assert.That(CliRunner.Fails("rate", Session, "42", "up"), Does.Contain("no individual #42"));
            Assert.That(CliRunner.Fails("rate", Session, "x", "up"), Does.Contain("'x' is not an individual id"));
            Assert.That(CliRunner.Fails("rate", Session, "2", "sideways"), Does.Contain("sideways"));
            Assert.That(CliRunner.Fails("breed", Session, "--parents", "2"), Does.Contain("--parents takes two ids"));
            Assert.That(CliRunner.Fails("breed", Session, "--parents", "2,2"), Does.Contain("two different parents"));
            Assert.That(CliRunner.Fails("breed", Session, "--parents", "2,77"), Does.Contain("#77 is not in the population"));
            Assert.That(CliRunner.Fails("breed", Session, "--offspring", "5"), Does.Contain("population size must be at least offspring per step + 2"));
            Assert.That(CliRunner.Fails("save", Session, "42", "--to", folder), Does.Contain("no individual #42"));
            Assert.That(CliRunner.Fails("save", Session, "2"), Does.Contain("--to"));
            File.WriteAllText(Path.Combine(folder, "a-file"), "x");
            Assert.That(CliRunner.Fails("save", Session, "2", "--to", Path.Combine(folder, "a-file")), Does.Contain("is a file"));
            Assert.That(CliRunner.Fails("undo", Session), Does.Contain("nothing to undo"));
            Assert.That(CliRunner.Fails("lineage", Session, "42"), Does.Contain("no individual #42"));
            Assert.That(CliRunner.Fails("list", folder), Does.Contain("has no population.json"));
            File.WriteAllText(Path.Combine(Session, "population.json"), "{ \"format\": ");
            Assert.That(CliRunner.Fails("list", Session), Does.Contain("population.json").And.Contain("damaged"));
        }

        [Test]
        public void TheDemoRunsAndSaysWhereTheResultsAre()
        {
            string output = Path.Combine(folder, "demo");
            var (exit, text, error) = CliRunner.Run("demo", "--out", output);
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(text, Does.Contain("step 12:").And.Contain("undo: step 10 taken back").And.Contain("saved #"));
            Assert.That(text, Does.Contain("session: " + Path.Combine(output, "session")));
            var session = EvolutionSession.Open(Path.Combine(output, "session"));
            Assert.That(session.Step, Is.EqualTo(12));
            Assert.That(session.Members.Count, Is.EqualTo(8));
            Assert.That(Directory.GetFiles(Path.Combine(output, "Assets", "ShaderEvo Elites")).Length, Is.EqualTo(1));
            string sheet = Path.Combine(output, "session", "index.html");
            Assert.That(text, Does.Contain("sheet:   " + sheet), "the demo ends with the contact sheet");
            Assert.That(System.Text.RegularExpressions.Regex.Matches(File.ReadAllText(sheet), "<img alt=\"preview of #").Count, Is.EqualTo(8), "its grid shows the population's previews");
            Assert.That(text, Does.Contain("(up").Or.Contain("(down"), "the simulated user votes on what the previews show");
            Assert.That(CliRunner.Fails("demo", "--out", output), Does.Contain("already holds files"));
        }

        [Test]
        public void KillingABreedNeverDamagesTheSession()
        {
            Init("--mutations", "8");
            var members = EvolutionSession.Open(Session).Members.Select(m => m.Id).ToList();
            string cli = typeof(Program).Assembly.Location;
            int records = 6, killed = 0;
            // Kills at spread-out moments of a breed (process start, breeding, writing); whatever the
            // moment, the session opens with its earlier individuals and a full population.
            foreach (int delay in new[] { 0, 150, 300, 450, 600, 750, 900, 1200 })
            {
                var start = new ProcessStartInfo("dotnet") { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
                foreach (var arg in new[] { cli, "breed", Session }) start.ArgumentList.Add(arg);
                using var process = Process.Start(start)!;
                if (!process.WaitForExit(delay))
                {
                    process.Kill(true);
                    killed++;
                }
                process.WaitForExit(60000);
                var session = EvolutionSession.Open(Session);
                Assert.That(session.Members.Count, Is.EqualTo(6), $"after a kill at {delay} ms");
                Assert.That(session.Records.Count, Is.GreaterThanOrEqualTo(records), "no individual is lost");
                records = session.Records.Count;
                foreach (var member in session.Members) Assert.That(File.Exists(session.FileOf(member.Id)), Is.True);
            }
            Assert.That(CliRunner.LastLine(CliRunner.Ok("check", Path.Combine(Session, "population")).Out), Is.EqualTo("check: 6 files, 6 valid, 0 invalid, 0 unreadable"));
            Assert.That(killed, Is.GreaterThan(0), "some breeds were killed");
            // However many of them finished (that depends on the machine's speed), the session goes on.
            CliRunner.Ok("breed", Session);
            Assert.That(EvolutionSession.Open(Session).Records.Count, Is.EqualTo(records + 2));
            Assert.That(members, Is.Not.Empty);
        }

        private static JsonObject JsonParse(string text) =>
            (JsonObject)JsonParser.ParseValue(new JsonSource(text, "output"), 0, text.Length, "the command's JSON");

        [Test]
        public void LocksAreSetAtInitAndChangedWithAStep()
        {
            string seed = Corpus.SeedGraph;
            Assert.That(CliRunner.Fails("init", Session, "--seed", seed, "--lock", "BaseColour"),
                Does.Contain("'BaseColour' is not a block of these graphs").And.Contain("BaseColor, NormalTS"));
            Assert.That(Directory.Exists(Session), Is.False);
            var (_, started, _) = CliRunner.Ok("init", Session, "--seed", seed, "--population", "4", "--lock", "basecolor,Smoothness");
            Assert.That(started, Does.Contain("locked: BaseColor, Smoothness"));
            Assert.That(CliRunner.Ok("info", seed).Out, Does.Contain("fragment BaseColor").And.Contain("fragment Smoothness"), "locks name blocks as info prints them");
            var (_, bred, _) = CliRunner.Ok("breed", Session, "--lock", "Metallic");
            Assert.That(bred, Does.Contain("locked: Metallic"));
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("locked: Metallic"), "a lock given with a step is kept");
            CliRunner.Ok("breed", Session, "--lock", "none");
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Not.Contain("locked:"));
            var all = string.Join(",", new[] { "Position", "Normal", "Tangent", "BaseColor", "NormalTS", "Metallic", "Smoothness", "Emission", "Occlusion" });
            Assert.That(CliRunner.Fails("breed", Session, "--lock", all), Does.Contain("every block is locked"));
            Assert.That(CliRunner.Ok("list", Session, "--json").Out, Does.Contain("\"locks\": []"), "the failed step changed no setting");
        }
    }
}
