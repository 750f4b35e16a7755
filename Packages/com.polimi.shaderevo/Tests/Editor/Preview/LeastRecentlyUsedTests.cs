using System;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Preview
{
    /// <summary>The look check's bounded cache, and that a preview it forgot is rendered again the same.</summary>
    [TestFixture]
    public sealed class LeastRecentlyUsedTests
    {
        [Test]
        public void AFullCacheForgetsTheEntryUsedLongestAgo()
        {
            var cache = new LeastRecentlyUsed<string, int>(2, StringComparer.Ordinal);
            cache.Set("a", 1);
            cache.Set("b", 2);
            Assert.That(cache.TryGet("a", out int a) && a == 1, Is.True, "a is now the most recently used");
            cache.Set("c", 3);
            Assert.That(cache.TryGet("b", out _), Is.False, "b was used longest ago");
            Assert.That(cache.TryGet("a", out _) && cache.TryGet("c", out _), Is.True);
            cache.Set("c", 4);
            Assert.That(cache.Count, Is.EqualTo(2), "setting a kept key replaces it");
            Assert.That(cache.TryGet("c", out int c) && c == 4, Is.True);
            Assert.That(() => new LeastRecentlyUsed<string, int>(0), Throws.TypeOf<ArgumentOutOfRangeException>());
        }

        [Test]
        public void AForgottenPreviewIsRenderedAgainTheSame()
        {
            var judge = new PreviewJudge();
            var seed = GraphDocument.Load(Corpus.SeedGraph);
            var first = judge.Preview(seed, "seed");
            Assert.That(judge.Preview(seed, "seed"), Is.SameAs(first), "kept");
            // Fill the cache with other keys (the same graph under other names), so the first is forgotten.
            for (int i = 0; i < PreviewJudge.Kept; i++) judge.Preview(seed, "other " + i);
            var again = judge.Preview(seed, "seed");
            Assert.That(again, Is.Not.SameAs(first), "forgotten, so rendered anew");
            Assert.That(again.Pixels, Is.EqualTo(first.Pixels));
            Assert.That(again.Covered, Is.EqualTo(first.Covered));
        }
    }
}
