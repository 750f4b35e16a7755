#nullable enable
using System;
using System.Globalization;
using System.Text;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// String escaping as Unity's JSON serializer does it: quote, backslash and control characters
    /// are escaped; '/' and non-ASCII characters are written as they are.
    /// </summary>
    public static class JsonStringEscaper
    {
        /// <summary>Decodes the characters between the quotes of a string literal the parser already checked.</summary>
        public static string Decode(string text, int start, int length)
        {
            int end = start + length;
            int backslash = text.IndexOf('\\', start, length);
            if (backslash < 0) return text.Substring(start, length);
            // Count the decoded length first so the result is allocated once, at its exact size.
            // Plain loops, not IndexOf: legacy files nest JSON in strings with an escape every few
            // characters, where a call per escape costs more than the scan.
            int decoded = length;
            for (int i = backslash; i < end; i++)
            {
                if (text[i] != '\\') continue;
                int width = text[i + 1] == 'u' ? 6 : 2;
                decoded -= width - 1;
                i += width - 1;
            }
            return string.Create(decoded, (text, backslash, start, end), (span, state) =>
            {
                var (source, first, from, to) = state;
                source.AsSpan(from, first - from).CopyTo(span);
                int written = first - from;
                for (int i = first; i < to; i++)
                {
                    char c = source[i];
                    if (c != '\\')
                    {
                        span[written++] = c;
                        continue;
                    }
                    char e = source[++i];
                    switch (e)
                    {
                        case 'n': span[written++] = '\n'; break;
                        case 'r': span[written++] = '\r'; break;
                        case 't': span[written++] = '\t'; break;
                        case 'b': span[written++] = '\b'; break;
                        case 'f': span[written++] = '\f'; break;
                        case 'u':
                            span[written++] = (char)int.Parse(source.Substring(i + 1, 4), NumberStyles.HexNumber, CultureInfo.InvariantCulture);
                            i += 4;
                            break;
                        default: span[written++] = e; break; // \" \\ \/
                    }
                }
            });
        }

        /// <summary>A surrogate without its pair cannot be written as UTF-8, so it is escaped.</summary>
        private static bool IsLoneSurrogate(string value, int i)
        {
            char c = value[i];
            if (char.IsHighSurrogate(c)) return i + 1 >= value.Length || !char.IsLowSurrogate(value[i + 1]);
            return char.IsLowSurrogate(c);
        }

        /// <summary>Appends <paramref name="value"/> as a quoted JSON string literal.</summary>
        public static void AppendQuoted(StringBuilder builder, string value)
        {
            builder.Append('"');
            int run = 0;
            for (int i = 0; i < value.Length; i++)
            {
                char c = value[i];
                string? escape = c switch
                {
                    '"' => "\\\"",
                    '\\' => "\\\\",
                    '\n' => "\\n",
                    '\r' => "\\r",
                    '\t' => "\\t",
                    '\b' => "\\b",
                    '\f' => "\\f",
                    _ => c < ' ' || IsLoneSurrogate(value, i) ? "\\u" + ((int)c).ToString("x4", CultureInfo.InvariantCulture) : null,
                };
                if (escape == null && char.IsHighSurrogate(c) && i + 1 < value.Length && char.IsLowSurrogate(value[i + 1])) i++;
                if (escape == null) continue;
                builder.Append(value, run, i - run).Append(escape);
                run = i + 1;
            }
            builder.Append(value, run, value.Length - run).Append('"');
        }
    }
}
