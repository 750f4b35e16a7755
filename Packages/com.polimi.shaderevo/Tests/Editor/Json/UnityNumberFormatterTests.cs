#nullable enable
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Json
{
    /// <summary>New numbers are printed exactly as Unity prints them, checked on every float Unity wrote in the corpus.</summary>
    [TestFixture]
    public sealed class UnityNumberFormatterTests
    {
        // A member's number value at any nesting level ('"key": ' ends the same way when escaped);
        // numbers inside strings such as custom function code are not Unity's and do not count.
        private static readonly Regex NumberToken = new Regex(@"(?<="": )-?\d+(\.\d+)?([eE][-+]?\d+)?(?=[\s,\]}\\])", RegexOptions.Compiled);

        [Test]
        public void ReproducesEveryFloatLexemeOfTheCorpus()
        {
            var lexemes = new SortedSet<string>(System.StringComparer.Ordinal);
            foreach (var file in Corpus.RelativeFiles())
                foreach (Match match in NumberToken.Matches(File.ReadAllText(Corpus.PathOf(file))))
                    if (match.Value.IndexOfAny(new[] { '.', 'e', 'E' }) >= 0) lexemes.Add(match.Value);
            Assert.That(lexemes.Count, Is.GreaterThan(10000), "the corpus holds many thousands of distinct float lexemes");
            var wrong = lexemes
                .Select(l => (Lexeme: l, Printed: UnityNumberFormatter.FormatFloat((float)double.Parse(l, CultureInfo.InvariantCulture))))
                .Where(p => p.Printed != p.Lexeme)
                .Take(20)
                .ToList();
            Assert.That(wrong, Is.Empty, "lexemes printed differently: " + string.Join(", ", wrong.Select(p => $"{p.Lexeme} -> {p.Printed}")));
        }

        [TestCase(0.1f, "0.10000000149011612")]
        [TestCase(0.3f, "0.30000001192092898")]
        [TestCase(1f, "1.0")]
        [TestCase(317f, "317.0")]
        [TestCase(100000f, "100000.0")]
        [TestCase(0f, "0.0")]
        [TestCase(-0f, "-0.0")]
        [TestCase(1e-5f, "0.000009999999747378752")]
        [TestCase(1e30f, "1.0000000150474662e30")]
        [TestCase(1.0000000116860974e-7f, "1.0000000116860974e-7")]
        [TestCase(float.MaxValue, "3.4028234663852887e38")]
        [TestCase(5.960464477539063e-8f, "5.960464477539063e-8")]
        [TestCase(-2.5f, "-2.5")]
        public void PrintsLikeUnity(float value, string expected)
        {
            // Values and texts from Unity files (and the format notes' worked examples).
            Assert.That(UnityNumberFormatter.FormatFloat(value), Is.EqualTo(expected));
        }

        [Test]
        public void KeepsUnitysDigitLoopQuirk()
        {
            // Upstream RapidJSON prints ...876 here; Unity's serializer prints ...875 (format notes §5.1).
            Assert.That(UnityNumberFormatter.FormatDouble(1066.9998779296875), Is.EqualTo("1066.9998779296875"));
        }

        [Test]
        public void RefusesNaNAndInfinity()
        {
            Assert.That(() => UnityNumberFormatter.FormatFloat(float.NaN), Throws.InstanceOf<System.ArgumentOutOfRangeException>());
            Assert.That(() => UnityNumberFormatter.FormatFloat(float.PositiveInfinity), Throws.InstanceOf<System.ArgumentOutOfRangeException>());
        }
    }
}
