#nullable enable
using System;
using System.Globalization;
using System.IO;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace Polimi.ShaderEvo.Core
{
    /// <summary>
    /// The layout of the plain JSON ShaderEvo writes through Newtonsoft (the session file, the
    /// command line's <c>--json</c> output): four spaces per level, <c>"key": value</c>, one element
    /// per line, <c>[]</c> for empty arrays, LF line endings on every platform. Shader Graph files are
    /// not written here: they go through the lossless model in <c>Core/Json</c>, which keeps their text.
    /// </summary>
    public static class PlainJson
    {
        /// <summary><paramref name="token"/> as indented text, with no line break after the last line.</summary>
        public static string Print(JToken token)
        {
            // The writer's own new line, not Environment.NewLine: the same state gives the same bytes everywhere.
            var text = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
            using (var writer = new JsonTextWriter(text) { Formatting = Formatting.Indented, Indentation = 4, IndentChar = ' ' })
                token.WriteTo(writer);
            return text.ToString();
        }

        /// <summary>
        /// A double in its shortest round-trip form (<c>2</c>, <c>0.01</c>, <c>1E-07</c>). Newtonsoft
        /// would write <c>2.0</c>; the raw form keeps the bytes ShaderEvo has always written, which
        /// every JSON reader (Newtonsoft included) reads back as the same double.
        /// </summary>
        /// <exception cref="ArgumentException">The value is NaN or infinite, which JSON cannot hold.</exception>
        public static JToken Number(double value)
        {
            if (double.IsNaN(value) || double.IsInfinity(value)) throw new ArgumentException($"JSON has no number {value}", nameof(value));
            return new JRaw(value.ToString("R", CultureInfo.InvariantCulture));
        }
    }
}
