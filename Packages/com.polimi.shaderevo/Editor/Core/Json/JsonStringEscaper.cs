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
            var result = new StringBuilder(length);
            result.Append(text, start, backslash - start);
            for (int i = backslash; i < end; i++)
            {
                char c = text[i];
                if (c != '\\')
                {
                    result.Append(c);
                    continue;
                }
                char e = text[++i];
                switch (e)
                {
                    case 'n': result.Append('\n'); break;
                    case 'r': result.Append('\r'); break;
                    case 't': result.Append('\t'); break;
                    case 'b': result.Append('\b'); break;
                    case 'f': result.Append('\f'); break;
                    case 'u':
                        result.Append((char)int.Parse(text.Substring(i + 1, 4), NumberStyles.HexNumber, CultureInfo.InvariantCulture));
                        i += 4;
                        break;
                    default: result.Append(e); break; // \" \\ \/
                }
            }
            return result.ToString();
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
                    _ => c < ' ' ? "\\u" + ((int)c).ToString("x4", CultureInfo.InvariantCulture) : null,
                };
                if (escape == null) continue;
                builder.Append(value, run, i - run).Append(escape);
                run = i + 1;
            }
            builder.Append(value, run, value.Length - run).Append('"');
        }
    }
}
