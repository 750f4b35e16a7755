using System;
using System.IO;
using System.Text;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>shaderevo roundtrip</c> and <c>shaderevo info</c>, as a user runs them.</summary>
    [TestFixture]
    public sealed class DocumentCommandTests
    {
        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-cli-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void RoundTripOfTheWholeCorpus()
        {
            var (exit, output, _) = CliRunner.Run("roundtrip", Corpus.FilesDirectory);
            Assert.That(CliRunner.LastLine(output), Is.EqualTo("roundtrip: 360 files, 360 identical, 0 changed, 0 unreadable"));
            Assert.That(exit, Is.EqualTo(0));
        }

        [Test]
        public void RoundTripFindsUpperCaseExtensionsAndReportsBadFiles()
        {
            string good = Path.Combine(Corpus.FilesDirectory, "github-Christoffr-Unity_Shaders_Collection", "Hologram.shadergraph");
            File.Copy(good, Path.Combine(folder, "Upper.SHADERGRAPH"));
            File.WriteAllText(Path.Combine(folder, "Broken.shadersubgraph"), "{\n    \"m_SGVersion\": 3,\n");
            File.WriteAllText(Path.Combine(folder, "notes.txt"), "not a graph");
            var (exit, output, _) = CliRunner.Run("roundtrip", folder, Path.Combine(folder, "missing.shadergraph"));
            Assert.That(output, Does.Contain("Broken.shadersubgraph:3:1: expected a member name in quotes, found the end of the file"));
            Assert.That(output, Does.Contain("missing.shadergraph: no such file or folder"));
            Assert.That(CliRunner.LastLine(output), Is.EqualTo("roundtrip: 3 files, 1 identical, 0 changed, 2 unreadable"));
            Assert.That(exit, Is.EqualTo(1));
        }

        [Test]
        public void RoundTripKeepsExtraBlankLinesBetweenObjects()
        {
            string path = Path.Combine(folder, "Odd.shadergraph");
            string good = File.ReadAllText(Path.Combine(Corpus.FilesDirectory, "github-Christoffr-Unity_Shaders_Collection", "Hologram.shadergraph"));
            File.WriteAllText(path, good.Replace("\n\n{", "\n\n\n{"));
            var (exit, output, _) = CliRunner.Run("roundtrip", path);
            Assert.That(CliRunner.LastLine(output), Is.EqualTo("roundtrip: 1 files, 1 identical, 0 changed, 0 unreadable"), "extra blank lines between objects are kept as they are");
            Assert.That(exit, Is.EqualTo(0));
        }

        [Test]
        public void InfoSummarizesAGraph()
        {
            var (exit, output, _) = CliRunner.Run("info", Path.Combine(Corpus.FilesDirectory, "github-Christoffr-Unity_Shaders_Collection", "Hologram.shadergraph"));
            Assert.That(exit, Is.EqualTo(0));
            Assert.That(output, Does.Contain("format: multi-JSON").And.Contain("target: UniversalTarget (URP), sub-target UniversalLitSubTarget, lit")
                .And.Contain("fragment BaseColor  <- connected").And.Contain("properties: 8"));
        }

        [Test]
        public void InfoOnBadInputIsOneClearLine()
        {
            string path = Path.Combine(folder, "Bad.shadergraph");
            File.WriteAllBytes(path, Encoding.UTF8.GetBytes("{\n    \"m_SerializableNodes\": 7\n}"));
            var (exit, output, error) = CliRunner.Run("info", path);
            Assert.That(exit, Is.Not.EqualTo(0));
            Assert.That(output, Is.Empty);
            Assert.That(error.Trim(), Is.EqualTo($"error: {path}:2:28: expected \"m_SerializableNodes\" to be an array, found a number"));
        }
    }
}
