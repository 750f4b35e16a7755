#nullable enable
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>Writes go through a temporary file and a rename: the target holds the old bytes or the new ones.</summary>
    [TestFixture]
    public sealed class AtomicFileTests
    {
        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-atomic-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void ReplacesAndCreatesWithoutLeavingTemporaryFiles()
        {
            string path = Path.Combine(folder, "Graph.shadergraph");
            AtomicFile.WriteAllBytes(path, new byte[] { 1, 2, 3 });
            Assert.That(File.ReadAllBytes(path), Is.EqualTo(new byte[] { 1, 2, 3 }));
            AtomicFile.WriteAllBytes(path, new byte[] { 4, 5 });
            Assert.That(File.ReadAllBytes(path), Is.EqualTo(new byte[] { 4, 5 }));
            Assert.That(Directory.GetFiles(folder).Select(Path.GetFileName), Is.EqualTo(new[] { "Graph.shadergraph" }));
        }

        [Test]
        public void AFailedWriteLeavesTheOldFile()
        {
            string path = Path.Combine(folder, "Graph.shadergraph");
            File.WriteAllText(path, "old");
            // The target is a folder now: the rename fails after the temporary file was written.
            string blocked = Path.Combine(folder, "Blocked");
            Directory.CreateDirectory(blocked);
            Assert.That(() => AtomicFile.WriteAllBytes(blocked, new byte[] { 1 }), Throws.InstanceOf<Exception>());
            Assert.That(File.ReadAllText(path), Is.EqualTo("old"));
            Assert.That(Directory.GetFiles(folder).Select(Path.GetFileName), Is.EqualTo(new[] { "Graph.shadergraph" }), "no temporary file is left behind");
            Assert.That(() => AtomicFile.WriteAllBytes(Path.Combine(folder, "missing", "x.shadergraph"), new byte[] { 1 }), Throws.InstanceOf<DirectoryNotFoundException>());
        }

        [TestCase(true)]
        [TestCase(false)]
        public void SeveralFilesAreEachReplacedWithoutLeavingTemporaryFiles(bool flush)
        {
            string first = Path.Combine(folder, "First.shadergraph"), second = Path.Combine(folder, "Second.shadergraph");
            File.WriteAllText(first, "old");
            AtomicFile.WriteAllBytes(new[] { (first, new byte[] { 1, 2 }), (second, new byte[] { 3 }) }, flush);
            Assert.That(File.ReadAllBytes(first), Is.EqualTo(new byte[] { 1, 2 }));
            Assert.That(File.ReadAllBytes(second), Is.EqualTo(new byte[] { 3 }));
            Assert.That(Directory.GetFiles(folder).Select(Path.GetFileName).OrderBy(n => n), Is.EqualTo(new[] { "First.shadergraph", "Second.shadergraph" }));
        }

        [TestCase(true)]
        [TestCase(false)]
        public void SeveralFilesOneOfWhichCannotBeWrittenLeaveEveryOldFile(bool flush)
        {
            string first = Path.Combine(folder, "First.shadergraph");
            File.WriteAllText(first, "old");
            Assert.That(() => AtomicFile.WriteAllBytes(new[] { (first, new byte[] { 1 }), (Path.Combine(folder, "missing", "x.shadergraph"), new byte[] { 2 }) }, flush),
                Throws.InstanceOf<DirectoryNotFoundException>());
            Assert.That(File.ReadAllText(first), Is.EqualTo("old"), "nothing is renamed before every file is written");
            Assert.That(Directory.GetFiles(folder).Select(Path.GetFileName), Is.EqualTo(new[] { "First.shadergraph" }), "no temporary file is left behind");
        }
    }
}
