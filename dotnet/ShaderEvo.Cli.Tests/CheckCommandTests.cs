using System;
using System.IO;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>shaderevo check</c>, as a user runs it.</summary>
    [TestFixture]
    public sealed class CheckCommandTests
    {
        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-check-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void TheWholeCorpusIsValid()
        {
            var (exit, output, _) = CliRunner.Run("check", Corpus.FilesDirectory);
            Assert.That(CliRunner.LastLine(output), Is.EqualTo("check: 360 files, 360 valid, 0 invalid, 0 unreadable"), output);
            Assert.That(exit, Is.EqualTo(0));
        }

        [Test]
        public void InvalidAndUnreadableFilesAreReported()
        {
            string good = Path.Combine(Corpus.FilesDirectory, "github-Christoffr-Unity_Shaders_Collection", "Hologram.shadergraph");
            File.Copy(good, Path.Combine(folder, "Good.shadergraph"));
            string text = File.ReadAllText(good);
            // Point one edge at a node that does not exist.
            int at = text.IndexOf("\"m_OutputSlot\": {\n                \"m_Node\": {\n                    \"m_Id\": \"", StringComparison.Ordinal);
            Assert.That(at, Is.GreaterThan(0));
            int id = at + "\"m_OutputSlot\": {\n                \"m_Node\": {\n                    \"m_Id\": \"".Length;
            File.WriteAllText(Path.Combine(folder, "Dangling.shadergraph"), text.Substring(0, id) + "00000000000000000000000000000000" + text.Substring(id + 32));
            File.WriteAllText(Path.Combine(folder, "Empty.shadergraph"), "");
            var (exit, output, _) = CliRunner.Run("check", folder);
            Assert.That(output, Does.Contain("Dangling.shadergraph: invalid").And.Contain("refers to node 00000000000000000000000000000000, which is not in the graph"));
            Assert.That(output, Does.Contain("Empty.shadergraph:1:1: the file is empty"));
            Assert.That(CliRunner.LastLine(output), Is.EqualTo("check: 3 files, 1 valid, 1 invalid, 1 unreadable"));
            Assert.That(exit, Is.EqualTo(1));

            var (jsonExit, json, _) = CliRunner.Run("check", folder, "--json");
            Assert.That(jsonExit, Is.EqualTo(1));
            Assert.That(json, Does.Contain("\"status\": \"invalid\"").And.Contain("\"severity\": \"error\"").And.Contain("\"unreadable\": 1"));
            Assert.That(() => Polimi.ShaderEvo.Core.Json.JsonParser.ParseValue(new Polimi.ShaderEvo.Core.Json.JsonSource(json, "out"), 0, json.Length, "JSON"), Throws.Nothing, "--json prints one JSON document");
        }
    }
}
