#nullable enable
using System;
using System.Globalization;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// A JSON number kept as its lexeme, so values are written back exactly as read. New values
    /// are printed the way Unity prints them: floats through <see cref="UnityNumberFormatter"/>,
    /// integers plainly.
    /// </summary>
    public sealed class JsonNumber : JsonNode
    {
        private string? lexeme;

        internal JsonNumber() { }

        private JsonNumber(string lexeme) => this.lexeme = lexeme;

        /// <summary>A float as Unity writes it (e.g. 0.1f is <c>0.10000000149011612</c>).</summary>
        public static JsonNumber FromFloat(float value) => new JsonNumber(UnityNumberFormatter.FormatFloat(value));

        /// <summary>An integer (ids, enums, flags).</summary>
        public static JsonNumber FromInteger(long value) => new JsonNumber(value.ToString(CultureInfo.InvariantCulture));

        /// <inheritdoc />
        public override JsonKind Kind => JsonKind.Number;

        /// <summary>The number exactly as written.</summary>
        public string Lexeme => lexeme ??= Source!.Text.Substring(RawStart, RawLength);

        /// <summary>True when the lexeme has no fraction or exponent (Unity writes every float with one).</summary>
        public bool IsInteger => Lexeme.IndexOfAny(FloatMarks) < 0;

        /// <summary>The value as a double; a value beyond double's range is a located <see cref="ShaderGraphFormatException"/>.</summary>
        public double ToDouble()
        {
            // TryParse: Mono's Parse throws on overflow where .NET Core returns infinity.
            if (!double.TryParse(Lexeme, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || double.IsInfinity(value))
                throw Error($"expected a number within the range of a double, found {Lexeme}");
            return value;
        }

        /// <summary>The value as a float (what Unity holds in memory); a value beyond float's range is a located error.</summary>
        public float ToSingle()
        {
            float value = (float)ToDouble();
            if (float.IsInfinity(value)) throw Error($"expected a number within the range of a float, found {Lexeme}");
            return value;
        }

        /// <summary>The value as a 64-bit integer; <see cref="FormatException"/> style failures are reported as false.</summary>
        public bool TryToInt64(out long result) =>
            long.TryParse(Lexeme, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out result);

        /// <inheritdoc />
        public override JsonNode Clone()
        {
            var clone = new JsonNumber(Lexeme);
            clone.CopySourceFrom(this);
            return clone;
        }

        private static readonly char[] FloatMarks = { '.', 'e', 'E' };
    }
}
