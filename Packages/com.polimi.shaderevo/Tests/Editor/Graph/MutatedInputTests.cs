#nullable enable
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>
    /// Corrupted real files (bytes flipped, deleted or duplicated, files cut short) either read, or
    /// fail with a located <see cref="ShaderGraphFormatException"/>: no other exception, also when
    /// the model is then walked and summarized.
    /// </summary>
    [TestFixture]
    public sealed class MutatedInputTests
    {
        private static readonly string[] Seeds =
        {
            "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph",
            "github-gamedevbill-Tutorials/CartFire.shadergraph",
            "github-RadonRaph-ShaderGraphLighting/EnvironmentReflection.shadersubgraph",
            "github-Unity-Technologies-ShaderGraph/Vector1PropGraph.ShaderGraph",
        };

        [Test]
        public void CorruptedFilesFailCleanly([Range(0, 3)] int seedIndex)
        {
            byte[] original = File.ReadAllBytes(Corpus.PathOf(Seeds[seedIndex]));
            var random = new Random(1000 + seedIndex);
            int failures = 0;
            for (int round = 0; round < 150; round++)
            {
                byte[] bytes = Mutate(original, random);
                try
                {
                    var document = GraphDocument.FromBytes(bytes, "mutated.shadergraph");
                    GraphSummary.Describe(document);
                    foreach (var slot in document.Nodes.SelectMany(n => n.Slots))
                    {
                        _ = slot.Direction;
                        _ = slot.Stage;
                        _ = slot.DisplayName;
                    }
                    Assert.That(document.ToBytes(), Is.EqualTo(bytes), "whatever reads also writes back as read");
                }
                catch (ShaderGraphFormatException e)
                {
                    failures++;
                    Assert.That(e.Message, Does.StartWith("mutated.shadergraph"));
                    Assert.That(e.Line > 0 || e.ObjectId != null || e.Problem.Contains("byte offset") || e.Problem.Contains("UTF"), Is.True, "the error says where: " + e.Message);
                }
            }
            Assert.That(failures, Is.GreaterThan(10), "most mutations break the file");
        }

        // JSON's structural characters, the escape character, NUL and a line feed.
        private const string Specials = "{}[]\",:\\\0\n";

        private static byte[] Mutate(byte[] original, Random random)
        {
            var bytes = original.ToList();
            int edits = 1 + random.Next(4);
            for (int i = 0; i < edits && bytes.Count > 1; i++)
            {
                int at = random.Next(bytes.Count);
                switch (random.Next(5))
                {
                    case 0: bytes[at] = (byte)random.Next(256); break;
                    case 1: bytes.RemoveAt(at); break;
                    case 2: bytes.Insert(at, bytes[random.Next(bytes.Count)]); break;
                    case 3: bytes.RemoveRange(at, bytes.Count - at); break;
                    default: bytes[at] = (byte)Specials[random.Next(Specials.Length)]; break;
                }
            }
            return bytes.ToArray();
        }
    }
}
