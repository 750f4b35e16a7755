#nullable enable
using System.Linq;
using System.Text;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>Text is encoded in pieces (never as one large string): the pieces' seams must not show in the bytes.</summary>
    [TestFixture]
    public sealed class ShaderGraphTextTests
    {
        [TestCase(0)]
        [TestCase(8190)]
        [TestCase(8191)]
        [TestCase(16383)]
        [TestCase(20000)]
        public void PiecesEncodeAsTheWholeText(int before)
        {
            // A character pair (an emoji) and accented letters where a piece ends.
            string text = new string('a', before) + "\U0001F600é\U0001F9EAÿ" + new string('b', 9000);
            var builder = new StringBuilder();
            foreach (var part in text.Select(c => c.ToString())) builder.Append(part);
            Assert.That(ShaderGraphText.Encode(builder, false), Is.EqualTo(Encoding.UTF8.GetBytes(text)));
            Assert.That(ShaderGraphText.Encode(builder, true), Is.EqualTo(new byte[] { 0xEF, 0xBB, 0xBF }.Concat(Encoding.UTF8.GetBytes(text)).ToArray()));
        }

        [Test]
        public void EmptyTextIsNoBytesOrTheByteOrderMark()
        {
            Assert.That(ShaderGraphText.Encode(new StringBuilder(), false), Is.Empty);
            Assert.That(ShaderGraphText.Encode(new StringBuilder(), true), Is.EqualTo(new byte[] { 0xEF, 0xBB, 0xBF }));
        }

        [Test]
        public void AHalfCharacterPairIsRefused()
        {
            Assert.That(() => ShaderGraphText.Encode(new StringBuilder("a\uD83D"), false), Throws.InstanceOf<EncoderFallbackException>());
        }
    }
}
