using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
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
            Assert.That(CliRunner.Run("mutate", Path.Combine(folder, "none.shadergraph"), "--out", folder).Error, Does.Contain("none.shadergraph: no such file"));
        }

        [Test]
        public void CrossWritesTwoValidOffspring()
        {
            string other = Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph");
            var (exit, output, error) = CliRunner.Run("cross", Seed, other, "--out", folder, "--rng", "3");
            Assert.That(exit, Is.EqualTo(0), error);
            Assert.That(output, Does.Contain("crossover: exchanged the subtree"));
            Assert.That(Directory.GetFiles(folder).Length, Is.EqualTo(2));
            Assert.That(CliRunner.LastLine(CliRunner.Run("check", folder).Out), Is.EqualTo("check: 2 files, 2 valid, 0 invalid, 0 unreadable"));
        }

        [Test]
        public void AnEmptyOutputFolderIsOneErrorLine()
        {
            foreach (var args in new[] { new[] { "cross", Seed, Seed, "--out", "" }, new[] { "mutate", Seed, "--out", "" }, new[] { "init", "", "--seed", Seed } })
            {
                var (exit, _, error) = CliRunner.Run(args);
                Assert.That(exit, Is.EqualTo(1), string.Join(" ", args));
                Assert.That(error, Does.StartWith("error: "), string.Join(" ", args));
                Assert.That(error.TrimEnd().Split('\n').Length, Is.EqualTo(1), string.Join(" ", args));
            }
        }

        /// <summary>Hologram with one change made in its text, written into the test folder.</summary>
        private string Altered(string name, Action<GraphDocument> change)
        {
            var document = GraphDocument.Load(Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph"));
            change(document);
            string path = Path.Combine(folder, name);
            File.WriteAllText(path, document.ToText());
            return path;
        }

        [Test]
        public void AColorPropertyWithAStringChannelIsLeftAloneByMutations()
        {
            // Valid to check (Unity reads such a channel as 0), and it once crashed perturb constant.
            string odd = Altered("Odd Color.shadergraph", d => ((JsonObject)d.Properties.First(p => p.ShortTypeName == "ColorShaderProperty").Value!).Set("r", new JsonString("")));
            Assert.That(CliRunner.Run("check", odd).Exit, Is.EqualTo(0));
            var (exit, _, error) = CliRunner.Run("mutate", odd, "--count", "12", "--strength", "high", "--mutations", "3", "--out", Path.Combine(folder, "out"));
            Assert.That(exit, Is.EqualTo(0), error);
        }

        [Test]
        public void InvalidGraphsAreRefusedWithTheirDiagnostics()
        {
            string fromInput = Altered("From Input.shadergraph", d =>
            {
                // The first edge now starts at its own input slot.
                var edge = (JsonObject)((JsonArray)d.Root.Json["m_Edges"]!)[0];
                ((JsonObject)edge["m_OutputSlot"]!).Set("m_SlotId", ((JsonObject)edge["m_InputSlot"]!)["m_SlotId"]!.Clone())
                    .Set("m_Node", ((JsonObject)edge["m_InputSlot"]!)["m_Node"]!.Clone());
            });
            string broken = Altered("Broken Reference.shadergraph", d => ((JsonArray)d.Root.Json["m_Nodes"]!).Add(new JsonObject().Set("m_Id", new JsonString("0123456789abcdef0123456789abcdef"))));
            string other = Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph");
            foreach (var bad in new[] { fromInput, broken })
            {
                Assert.That(CliRunner.Run("check", bad).Exit, Is.EqualTo(1), "check calls it invalid");
                foreach (var args in new[] { new[] { "cross", bad, other }, new[] { "cross", other, bad }, new[] { "mutate", bad } })
                {
                    var (exit, _, error) = CliRunner.Run(args.Concat(new[] { "--out", Path.Combine(folder, "out") }).ToArray());
                    Assert.That(exit, Is.EqualTo(1), string.Join(" ", args));
                    Assert.That(error, Does.StartWith("error: seed " + bad + " is not a valid shader graph, so its offspring could not be: "));
                    Assert.That(error.TrimEnd().Split('\n').Length, Is.EqualTo(1), "one error line");
                }
            }
            Assert.That(Directory.Exists(Path.Combine(folder, "out")), Is.False, "nothing is written");
        }
    }
}
