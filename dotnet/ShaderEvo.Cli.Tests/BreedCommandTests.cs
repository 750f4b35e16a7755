using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>shaderevo mutate</c> and <c>shaderevo cross</c>, as a user runs them.</summary>
    [TestFixture]
    public sealed class BreedCommandTests
    {
        private string folder = "";

        private static string Seed => Corpus.SeedGraph;

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-breed-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void MutateWritesValidVariantsReproducibly()
        {
            byte[] seedBefore = File.ReadAllBytes(Seed);
            string a = Path.Combine(folder, "a"), b = Path.Combine(folder, "b");
            var (exit, output, error) = CliRunner.Run("mutate", Seed, "--count", "4", "--out", a, "--strength", "high", "--mutations", "3", "--rng", "11");
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(output, Does.Contain("Noise Seed Variant 004.shadergraph"));
            Assert.That(output.Split('\n').Count(l => l.StartsWith("  ")), Is.GreaterThanOrEqualTo(4), "each file is printed with its operations");
            CliRunner.Run("mutate", Seed, "--count", "4", "--out", b, "--strength", "high", "--mutations", "3", "--rng", "11");
            foreach (var file in Directory.GetFiles(a))
                Assert.That(File.ReadAllBytes(file), Is.EqualTo(File.ReadAllBytes(Path.Combine(b, Path.GetFileName(file)))), "same arguments, same bytes");
            var (checkExit, checkOutput, _) = CliRunner.Run("check", a);
            Assert.That(CliRunner.LastLine(checkOutput), Is.EqualTo("check: 4 files, 4 valid, 0 invalid, 0 unreadable"));
            Assert.That(checkExit, Is.EqualTo(0));
            Assert.That(File.ReadAllBytes(Seed), Is.EqualTo(seedBefore), "the seed is only read");

            var (again, _, againError) = CliRunner.Run("mutate", Seed, "--count", "4", "--out", a, "--rng", "11");
            Assert.That(again, Is.EqualTo(1));
            Assert.That(againError, Does.Contain("already exists"));
        }

        [Test]
        public void MutateAcceptsLegacySeedsAndRejectsBadValues()
        {
            string legacy = Corpus.PathOf("github-gamedevbill-Tutorials/CartFire.shadergraph");
            var (exit, _, error) = CliRunner.Run("mutate", legacy, "--count", "2", "--out", folder, "--no-expand");
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(CliRunner.LastLine(CliRunner.Run("check", folder).Out), Is.EqualTo("check: 2 files, 2 valid, 0 invalid, 0 unreadable"));
            Assert.That(CliRunner.Run("mutate", Seed, "--count", "0", "--out", folder).Error, Does.Contain("--count must be at least 1"));
            Assert.That(CliRunner.Run("mutate", Seed, "--expand", "2", "--out", folder).Error, Does.Contain("--expand must be between 0 and 1"));
            Assert.That(CliRunner.Run("mutate", Path.Combine(folder, "none.shadergraph"), "--out", folder).Error, Does.Contain("cannot be read"));
        }

        [Test]
        public void CrossWritesTwoValidOffspring()
        {
            string other = Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph");
            var (exit, output, error) = CliRunner.Run("cross", Seed, other, "--out", folder, "--rng", "3");
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(output, Does.Contain("crossover: exchanged the subtrees feeding"));
            Assert.That(Directory.GetFiles(folder).Length, Is.EqualTo(2));
            Assert.That(CliRunner.LastLine(CliRunner.Run("check", folder).Out), Is.EqualTo("check: 2 files, 2 valid, 0 invalid, 0 unreadable"));
        }
    }
}
