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
            string file = (string)run["bestFile"]!;
            Assert.That(Path.GetDirectoryName(Path.GetFullPath(file)), Is.EqualTo(Path.GetFullPath(folder)));
            Assert.That(GraphDocument.Load(file).Nodes, Is.Not.Empty, "the best individual's graph is written and reads back");
            Assert.That(File.ReadAllBytes(Graph("DiffuseLight")), Is.EqualTo(seedBefore), "the seed is only read");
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
        }
    }
}
