using System;
using System.IO;
using System.Linq;
using Newtonsoft.Json.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>shaderevo simulate</c>, as a user runs it: tiny budgets, real corpus graphs.</summary>
    [TestFixture]
    public sealed class SimulateCommandTests
    {
        private const string Project = "github-daniel-ilett-shader-graph-basics-2022-3/";
        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-simulate-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        private static string Graph(string name) => Corpus.PathOf(Project + name + ".shadergraph");

        private (int Exit, string Out, string Error) Simulate(string mode, string output, params string[] more) =>
            CliRunner.Run(new[] { "simulate", "--target", Graph("SpecularLight"), "--seed", Graph("DiffuseLight"), "--mode", mode, "--budget", "5",
                "--population", "4", "--rng", "3", "--threshold", "0.01", "--out", output }.Concat(more).ToArray());

        [TestCase("steady")]
        [TestCase("baseline")]
        public void PrintsEachStepAndWritesTheBestIndividual(string mode)
        {
            byte[] seedBefore = File.ReadAllBytes(Graph("DiffuseLight"));
            var (exit, text, error) = Simulate(mode, folder, "--json");
            Assert.That(exit, Is.EqualTo(0), error);
            var run = JObject.Parse(text);
            Assert.That((string?)run["mode"], Is.EqualTo(mode));
            Assert.That((bool)run["reached"]!, Is.False, "0.01 is out of reach in five actions");
            var screens = (JArray)run["screens"]!;
            Assert.That(screens.Count, Is.GreaterThan(1));
            var totals = screens.Select(s => (int)s["totalActions"]!).ToList();
            Assert.That(totals, Is.Ordered);
            Assert.That(totals.Last(), Is.EqualTo((int)run["actions"]!));
            Assert.That((int)run["actions"]!, Is.LessThanOrEqualTo(5));
            var best = screens.Select(s => (double)s["best"]!).ToList();
            Assert.That(best, Is.Ordered.Descending, "the best distance so far never grows");
            Assert.That((double)run["bestDistance"]!, Is.EqualTo(best.Last()));
            string file = (string)run["best"]!;
            Assert.That(Path.GetDirectoryName(Path.GetFullPath(file)), Is.EqualTo(Path.GetFullPath(folder)));
            Assert.That(GraphDocument.Load(file).Nodes, Is.Not.Empty, "the best individual's graph is written and reads back");
            Assert.That(File.ReadAllBytes(Graph("DiffuseLight")), Is.EqualTo(seedBefore), "the seed is only read");
        }

        [Test]
        public void JsonHasTheFieldsOtherToolsRead()
        {
            var (exit, text, error) = Simulate("baseline", folder, "--json", "--noise", "0.03", "--noise-rng", "4", "--time-thinking", "2");
            Assert.That(exit, Is.EqualTo(0), error);
            var run = JObject.Parse(text);
            Assert.That(run["reached"]!.Type, Is.EqualTo(JTokenType.Boolean));
            foreach (string field in new[] { "actions", "tilesSeen", "steps" }) Assert.That(run[field]!.Type, Is.EqualTo(JTokenType.Integer), field);
            Assert.That(run["userSeconds"]!.Type, Is.EqualTo(JTokenType.Float));
            Assert.That(run["bestDistance"]!.Type, Is.EqualTo(JTokenType.Float));
            Assert.That(File.Exists((string)run["best"]!), Is.True, "best is the path of the graph written into --out");
            Assert.That((double)run["noise"]!, Is.EqualTo(0.03));
            Assert.That((int)run["noiseRng"]!, Is.EqualTo(4));
            var time = (JObject)run["userTime"]!;
            Assert.That(((double)time["pointing"]!, (double)time["pressing"]!, (double)time["thinking"]!, (double)time["newTile"]!, (double)time["seenTile"]!),
                Is.EqualTo((1.1, 0.2, 2.0, 1.0, 0.25)), "the constants, one given, printed with the result");
            var screens = (JArray)run["screens"]!;
            Assert.That((int)screens[0]["newTiles"]!, Is.EqualTo(4), "the first screen is the population of four");
            Assert.That(screens.Sum(s => (double)s["userSeconds"]!), Is.EqualTo((double)run["userSeconds"]!).Within(0.05));
            Assert.That((double)screens.Last()["totalUserSeconds"]!, Is.EqualTo((double)run["userSeconds"]!).Within(0.01));
            Assert.That(screens.Sum(s => (int)s["newTiles"]!), Is.EqualTo((int)run["tilesSeen"]!));
            // Every screen but the last is thought about (2 s here) and left by a click; its tiles looked at.
            double expected = screens.Select((s, i) => 2 + ((int)s["actions"]! + (i < screens.Count - 1 ? 1 : 0)) * 1.3 + (int)s["newTiles"]! * 1.0 + (4 - (int)s["newTiles"]!) * 0.25).Sum();
            Assert.That((double)run["userSeconds"]!, Is.EqualTo(expected).Within(0.05));
        }

        [Test]
        public void TheTextReportsUserSecondsAndTheirConstants()
        {
            var (exit, text, error) = Simulate("steady", folder);
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(text, Does.Contain("user-seconds").And.Contain("tiles seen").And.Contain("1.1 s pointing + 0.2 s pressing").And.Contain("noise 0"));
        }

        [Test]
        public void TheSameRngGivesTheSameRunAndNeverOverwrites()
        {
            var (exit1, first, error1) = Simulate("steady", folder);
            var (exit2, second, error2) = Simulate("steady", folder);
            Assert.That(exit1, Is.EqualTo(0), error1);
            Assert.That(exit2, Is.EqualTo(0), error2);
            string Steps(string text) => string.Join("\n", text.Split('\n').Where(l => l.StartsWith("step ", StringComparison.Ordinal)));
            Assert.That(Steps(second), Is.EqualTo(Steps(first)));
            Assert.That(Steps(first), Does.StartWith("step 0: "));
            Assert.That(Directory.GetFiles(folder, "*.shadergraph").Length, Is.EqualTo(2), "the second run's best goes beside the first's, under a free name");
        }

        [Test]
        public void TheSuiteWritesUserSecondsTheirConstantsAndTheSuccessPlot()
        {
            var (exit, text, error) = CliRunner.Run("simulate-suite", "--corpus", Path.Combine(Corpus.Require(), "corpus"), "--out", folder,
                "--pairs", "1", "--edited", "0", "--runs", "1", "--budget", "3", "--modes", "steady", "--noise", "0.03");
            Assert.That(exit, Is.EqualTo(0), error);
            var runs = File.ReadAllLines(Path.Combine(folder, "runs.tsv"));
            var header = runs[0].Split('\t').ToList();
            Assert.That(header, Does.Contain("userSeconds").And.Contain("noise").And.Contain("kind").And.Contain("project"));
            Assert.That(runs.Length, Is.EqualTo(2), "one session");
            double seconds = double.Parse(runs[1].Split('\t')[header.IndexOf("userSeconds")], System.Globalization.CultureInfo.InvariantCulture);
            Assert.That(seconds, Is.GreaterThan(1.35 + 10 * 0.25), "at least a screen of ten tiles thought about");
            string summary = File.ReadAllText(Path.Combine(folder, "summary.md"));
            Assert.That(summary, Does.Contain("within 120 user-s").And.Contain("within 300 user-s").And.Contain("noise 0.03").And.Contain("1.1 s pointing"));
            Assert.That(text, Does.Contain("median user-seconds to the threshold"));
            Assert.That(File.ReadAllText(Path.Combine(folder, "success-noise-0.03.svg")), Does.StartWith("<svg").And.Contain("steady: "));
        }

        [Test]
        public void TheSuitePairsTheModesOnEditedAndSameProjectTargetsAtEachNoiseLevel()
        {
            var (exit, _, error) = CliRunner.Run("simulate-suite", "--corpus", Path.Combine(Corpus.Require(), "corpus"), "--out", folder,
                "--pairs", "1", "--edited", "2", "--runs", "1", "--budget", "2", "--noise", "0", "0.03");
            Assert.That(exit, Is.EqualTo(0), error);
            var targets = File.ReadAllLines(Path.Combine(folder, "targets.tsv")).Skip(1).Select(l => l.Split('\t')).ToList();
            var kept = targets.Where(t => t[0] != "dropped").ToList();
            Assert.That(kept.Select(t => t[1]), Is.EqualTo(new[] { "same-project", "edited", "edited" }));
            foreach (var edited in kept.Where(t => t[1] == "edited"))
            {
                // The edited target is written where Unity can open it, and its record says how it was made.
                var graph = GraphDocument.Load(Path.Combine(folder, edited[4]));
                Assert.That(graph.Nodes.Count, Is.GreaterThan(0));
                Assert.That(int.Parse(edited[6]), Is.AnyOf(2, 4, 8), "its edits");
                Assert.That(edited[7], Is.AnyOf("steady", "baseline"), "whose operators made it");
                Assert.That(double.Parse(edited[5], System.Globalization.CultureInfo.InvariantCulture), Is.GreaterThanOrEqualTo(0.04), "no look-alike of its seed");
                Assert.That(edited[9], Is.Not.Empty, "what its edits did");
            }
            Assert.That(targets.Where(t => t[0] == "dropped").All(t => t[9].Length > 0), Is.True, "each drop says why");
            var runs = File.ReadAllLines(Path.Combine(folder, "runs.tsv"));
            Assert.That(runs.Length, Is.EqualTo(1 + 2 * 3 * 2), "two noise levels × three targets × two modes");
            string summary = File.ReadAllText(Path.Combine(folder, "summary.md"));
            Assert.That(summary, Does.Contain("## Noise 0\n").And.Contain("## Noise 0.03\n"));
            Assert.That(summary, Does.Contain("McNemar p").And.Contain("95% interval").And.Contain("| edited | steady |").And.Contain("| same-project | baseline |"));
            Assert.That(File.Exists(Path.Combine(folder, "success-noise-0.svg")) && File.Exists(Path.Combine(folder, "distance-noise-0.03.svg")), Is.True);
        }

        [Test]
        public void BadInputGetsAClearError()
        {
            string missing = Path.Combine(folder, "nothing.shadergraph");
            var (exit, _, error) = CliRunner.Run("simulate", "--target", missing, "--seed", Graph("DiffuseLight"), "--out", folder);
            Assert.That(exit, Is.EqualTo(1));
            Assert.That(error, Does.Contain(missing));
            var (badMode, _, modeError) = CliRunner.Run("simulate", "--target", Graph("SpecularLight"), "--seed", Graph("DiffuseLight"), "--mode", "fast");
            Assert.That(badMode, Is.Not.EqualTo(0));
            Assert.That(modeError, Does.Contain("fast"));
            var (badBudget, _, budgetError) = CliRunner.Run("simulate", "--target", Graph("SpecularLight"), "--seed", Graph("DiffuseLight"), "--budget", "0", "--out", folder);
            Assert.That(badBudget, Is.EqualTo(1));
            Assert.That(budgetError, Does.Contain("budget"));
            var (badNoise, _, noiseError) = CliRunner.Run("simulate", "--target", Graph("SpecularLight"), "--seed", Graph("DiffuseLight"), "--noise", "-1", "--out", folder);
            Assert.That(badNoise, Is.EqualTo(1));
            Assert.That(noiseError, Does.Contain("noise"));
        }
    }
}
