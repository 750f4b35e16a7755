#nullable enable
using System.Text;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>How a changed round trip is reported.</summary>
    [TestFixture]
    public sealed class RoundTripTests
    {
        private static byte[] Utf8(string text) => Encoding.UTF8.GetBytes(text);

        [Test]
        public void NamesTheFirstDifferingLine()
        {
            Assert.That(RoundTrip.FirstDifferingLine(Utf8("{\n    \"x\": 1.0\n}"), Utf8("{\n    \"x\": 1\n}")),
                Is.EqualTo("line 2: file has \"    \"x\": 1.0\", written \"    \"x\": 1\""));
        }

        [Test]
        public void ShowsLineEndingDifferences()
        {
            Assert.That(RoundTrip.FirstDifferingLine(Utf8("{\r\n}"), Utf8("{\n}")), Is.EqualTo("line 1: file has \"{\\r\", written \"{\""));
        }

        [Test]
        public void ReportsATruncatedOutput()
        {
            Assert.That(RoundTrip.FirstDifferingLine(Utf8("{\n}\n\n"), Utf8("{\n}")), Is.EqualTo("line 3: file has \"\", written text ends"));
        }
    }
}
