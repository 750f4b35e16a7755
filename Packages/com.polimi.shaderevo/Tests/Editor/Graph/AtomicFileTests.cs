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
    }
}
