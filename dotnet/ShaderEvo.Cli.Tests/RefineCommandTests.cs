using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>refine</c> as a user runs it, and <c>init --jitter on</c>.</summary>
    [TestFixture]
    public sealed class RefineCommandTests
    {
        private string folder = "";

        private string Session => Path.Combine(folder, "session");

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-refine-cli-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void ARefineFromTheCommandLine()
        {
            CliRunner.Ok("init", Session, "--seed", Corpus.SeedGraph, "--population", "5", "--rng", "2");
            Assert.That(CliRunner.Fails("refine", Session), Does.Contain("no refine is open"));
            var opened = CliRunner.Ok("refine", Session, "3", "--strip", "4").Out;
            Assert.That(opened, Does.Contain("refine of #3: round 1, 0 picks"));
            Assert.That(opened, Does.Contain("refine/variant-4.shadergraph"));
            Assert.That(File.ReadAllText(Path.Combine(Session, "refine", "variant-1.shadergraph")),
                Is.EqualTo(File.ReadAllText(Path.Combine(Session, "population", "individual-0003.shadergraph"))), "variant 1 is the tile");
            Assert.That(CliRunner.Fails("breed", Session), Does.Contain("refine of #3 is open"));
            Assert.That(CliRunner.Fails("refine", Session, "--pick", "5"), Does.Contain("variant 5 is not one of the strip's 1 to 4"));
            Assert.That(CliRunner.Fails("refine", Session, "--pick", "2", "--finish"), Does.Contain("give one of"));
            string text = CliRunner.Ok("refine", Session, "--pick", "2", "--json").Out;
            var picked = (JsonObject)JsonParser.ParseValue(new JsonSource(text, "output"), 0, text.Length, "the command's JSON");
            Assert.That(picked["picks"]!.ToString(), Is.EqualTo("1"));
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("refining #3: round 2"));
            Assert.That(CliRunner.Ok("list", Session, "--json").Out, Does.Contain("\"refine\": {"));
            Assert.That(((JsonArray)picked["variants"]!).Count, Is.EqualTo(4));
            Assert.That(CliRunner.Ok("refine", Session, "--undo").Out, Does.Contain("round 1, 0 picks"));
            CliRunner.Ok("refine", Session, "--pick", "3");
            var finished = CliRunner.Ok("refine", Session, "--finish").Out;
            Assert.That(finished, Does.Contain("added #6"));
            Assert.That(finished, Does.Contain("refine of #3: 1 pick"));
            Assert.That(finished, Does.Contain("removed #3"));
            Assert.That(Directory.Exists(Path.Combine(Session, "refine")), Is.False, "the strip's files go with the refine");
            Assert.That(CliRunner.Ok("list", Session).Out, Does.Contain("population/individual-0006.shadergraph").And.Not.Contain("refining"));
            CliRunner.Ok("breed", Session);
        }

        [Test]
        public void JitterIsOffUnlessAskedAndKeptInTheSession()
        {
            CliRunner.Ok("init", Session, "--seed", Corpus.SeedGraph, "--population", "5");
            Assert.That(File.ReadAllText(Path.Combine(Session, "population.json")), Does.Not.Contain("jitterConstants"));
            string other = Path.Combine(folder, "jitter");
            CliRunner.Ok("init", other, "--seed", Corpus.SeedGraph, "--population", "5", "--jitter", "on");
            Assert.That(File.ReadAllText(Path.Combine(other, "population.json")), Does.Contain("\"jitterConstants\": true"));
            Assert.That(CliRunner.Fails("init", Path.Combine(folder, "bad"), "--seed", Corpus.SeedGraph, "--jitter", "maybe"), Does.Contain("maybe"));
        }
    }
}
