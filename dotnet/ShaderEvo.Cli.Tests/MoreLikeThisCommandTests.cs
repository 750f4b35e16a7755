using System;
using System.IO;
using System.Linq;
using Newtonsoft.Json.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>breed --like</c>, <c>--replace</c>, <c>--like-offspring</c>, the look-alike measure and the simulated user's options, as a user runs them.</summary>
    [TestFixture]
    public sealed class MoreLikeThisCommandTests
    {
        private const string Project = "github-daniel-ilett-shader-graph-basics-2022-3/";
        private string folder = "";

        private string Session => Path.Combine(folder, "session");

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-like-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        private static string Ok(params string[] args) => CliRunner.Ok(args).Out;

        private static string Fails(params string[] args)
        {
            var (exit, _, error) = CliRunner.Run(args);
            Assert.That(exit, Is.EqualTo(1));
            return error;
        }

        [Test]
        public void BreedLikeMakesMutatedCopiesOfOneMember()
        {
            Ok("init", Session, "--seed", Corpus.SeedGraph, "--population", "8", "--rng", "4", "--replace", "worst", "--like-offspring", "4");
            var settings = JObject.Parse(Ok("list", Session, "--json"))["settings"]!;
            Assert.That((string?)settings["replacement"], Is.EqualTo("worst"));
            Assert.That((int?)settings["likeOffspring"], Is.EqualTo(4));
            var step = JObject.Parse(Ok("breed", Session, "--like", "#3", "--json"));
            Assert.That((string?)step["selection"], Is.EqualTo("like"));
            Assert.That(step["parents"]!.Select(p => (int)p), Is.EqualTo(new[] { 3 }));
            var added = (JArray)step["added"]!;
            Assert.That(added.Count, Is.EqualTo(4));
            Assert.That(added.All(a => a["parents"]!.Select(p => (int)p).SequenceEqual(new[] { 3 })), Is.True);
            Assert.That(Ok("breed", Session, "--like", "3", "--like-offspring", "2"), Does.StartWith("step 2: more like #3"));
            Assert.That(Fails("breed", Session, "--like", "3", "--parents", "1,2"), Does.Contain("not both"));
            Assert.That(Fails("breed", Session, "--like", "999"), Does.Contain("#999"));
            Assert.That(Fails("breed", Session, "--like", "3", "--like-offspring", "7"), Does.Contain("between 1 and population size - 2 = 6"));
            Assert.That(Fails("init", Path.Combine(folder, "bad"), "--seed", Corpus.SeedGraph, "--replace", "best"), Does.Contain("best"));
        }

        [Test]
        public void TheBaselineRefusesLikeAndTheLookAlikeMeasureIsASetting()
        {
            Ok("init", Session, "--seed", Corpus.SeedGraph, "--population", "6", "--mode", "baseline");
            Assert.That(Fails("breed", Session, "--like", "2"), Does.Contain("steady-state step"));
            string other = Path.Combine(folder, "local");
            Ok("init", other, "--seed", Corpus.SeedGraph, "--population", "6", "--look-alike-measure", "local", "--local-look-alike", "6");
            var settings = JObject.Parse(Ok("list", other, "--json"))["settings"]!;
            Assert.That((string?)settings["lookAlikeMeasure"], Is.EqualTo("local"));
            Assert.That((double?)settings["localLookAlike"], Is.EqualTo(6));
            string plain = Path.Combine(folder, "plain");
            Ok("init", plain, "--seed", Corpus.SeedGraph, "--population", "6");
            var defaults = (JObject)JObject.Parse(Ok("list", plain, "--json"))["settings"]!;
            Assert.That(defaults.Properties().Select(p => p.Name), Has.None.AnyOf("replacement", "likeOffspring", "localLookAlike"), "off by default, and not written");
            Assert.That((string?)defaults["lookAlikeMeasure"], Is.EqualTo("local"), "the default measure, written so that the file means the same to every version");
            string tile = Path.Combine(folder, "tile");
            Ok("init", tile, "--seed", Corpus.SeedGraph, "--population", "6", "--look-alike-measure", "tile");
            Assert.That(((JObject)JObject.Parse(Ok("list", tile, "--json"))["settings"]!)["lookAlikeMeasure"], Is.Null, "the tile distance is what a file without the field means");
        }

        [Test]
        public void TheSimulatedUserTakesALikeMarginAndAReplacementRule()
        {
            string Graph(string name) => Corpus.PathOf(Project + name + ".shadergraph");
            string[] Simulate(params string[] more) => new[] { "simulate", "--target", Graph("SpecularLight"), "--seed", Graph("DiffuseLight"), "--budget", "4",
                "--population", "5", "--rng", "3", "--threshold", "0.01", "--out", folder, "--json" }.Concat(more).ToArray();
            var liking = JObject.Parse(Ok(Simulate("--like-margin", "0.000001", "--replace", "worst")));
            var plain = JObject.Parse(Ok(Simulate("--like-margin", "off")));
            Assert.That(liking["screens"]!.Count(), Is.GreaterThan(plain["screens"]!.Count()), "a \"more like this\" is one action a screen, where the votes are several");
            JObject WithoutFile(string json)
            {
                var result = JObject.Parse(json);
                result.Remove("best"); // a free name in --out, another each run
                return result;
            }
            Assert.That(JToken.DeepEquals(WithoutFile(Ok(Simulate())), WithoutFile(Ok(Simulate("--like-margin", "0.03")))), Is.True, "the user's margin unless told: 0.03");
            Assert.That(Fails(Simulate("--like-margin", "often")), Does.Contain("--like-margin often: expected a distance (above 0, at most 1) or off"));
            Assert.That(Fails(Simulate("--like-margin", "0")), Does.Contain("the like margin must be above 0"));
            Assert.That(Fails(Simulate("--replace", "best")), Does.Contain("best"));
        }
    }
}
