#nullable enable
using System.IO;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>Every real file of the corpus reads and writes back byte for byte.</summary>
    [TestFixture]
    public sealed class CorpusRoundTripTests
    {
        [TestCaseSource(typeof(Corpus), nameof(Corpus.FileCases))]
        public void WritesBackIdentical(string relative)
        {
            string path = Corpus.PathOf(relative);
            byte[] original = File.ReadAllBytes(path);
            var document = GraphDocument.FromBytes(original, path);
            byte[] written = document.ToBytes();
            // Compared by hand: NUnit's collection equality is slow on 800 KB arrays.
            Assert.That(Bytes.FirstDifference(original, written), Is.EqualTo(-1), $"{relative} changed on a round trip (value = first differing byte)");
        }

        [Test]
        public void CorpusHasAllFiles()
        {
            Corpus.Require();
            Assert.That(Corpus.RelativeFiles().Count, Is.EqualTo(360), "the corpus README promises 360 files");
        }
    }
}
