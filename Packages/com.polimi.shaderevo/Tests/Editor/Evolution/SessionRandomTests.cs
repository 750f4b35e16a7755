#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Tests.Evolution
{
    /// <summary>The session's random generator: restorable state, ranges, and an even spread.</summary>
    [TestFixture]
    public sealed class SessionRandomTests
    {
        [Test]
        public void ARestoredStateContinuesTheSameSequence()
        {
            var random = new SessionRandom(42);
            for (int i = 0; i < 100; i++) random.Next(7);
            var copy = SessionRandom.FromState(random.State)!;
            Assert.That(Enumerable.Range(0, 200).Select(_ => copy.Next(1000)), Is.EqualTo(Enumerable.Range(0, 200).Select(_ => random.Next(1000))));
            Assert.That(copy.NextDouble(), Is.EqualTo(random.NextDouble()));
            Assert.That(new SessionRandom(42).State, Is.Not.EqualTo(new SessionRandom(43).State));
        }

        [Test]
        public void MalformedStatesAreRefused()
        {
            Assert.That(SessionRandom.FromState(""), Is.Null);
            Assert.That(SessionRandom.FromState(new string('0', 64)), Is.Null, "the all-zero state is xoshiro's fixed point");
            Assert.That(SessionRandom.FromState(new string('g', 64)), Is.Null);
        }

        [Test]
        public void DrawsStayInRangeAndSpreadEvenly()
        {
            var random = new SessionRandom(7);
            var counts = new int[10];
            for (int i = 0; i < 100000; i++) counts[random.Next(10)]++;
            Assert.That(counts.All(c => c > 9500 && c < 10500), Is.True, string.Join(",", counts));
            for (int i = 0; i < 1000; i++)
            {
                Assert.That(random.Next(-5, 5), Is.InRange(-5, 4));
                double x = random.NextDouble();
                Assert.That(x >= 0 && x < 1, Is.True);
            }
            Assert.That(random.Next(int.MinValue, int.MaxValue), Is.InRange(int.MinValue, int.MaxValue - 1));
        }
    }
}
