#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// Parses JSON into a lossless <see cref="JsonNode"/> tree: every node keeps the span of text it
    /// came from. Errors are <see cref="ShaderGraphFormatException"/>s naming the file, line and
    /// column and what was expected. Nesting deeper than <see cref="MaxDepth"/> is rejected rather
    /// than risking the stack.
    /// </summary>
    public sealed class JsonParser
    {
        /// <summary>Deepest nesting accepted; Shader Graph objects nest about six levels.</summary>
        public const int MaxDepth = 128;

        private readonly JsonSource source;
        private readonly string text;
        private readonly int end;
        private readonly NameTable names;
        private int position;

        // Members and items are gathered on shared stacks and copied into exactly sized lists once an
        // object or array closes: growing a list per container was most of the garbage of a read.
        [System.ThreadStatic] private static List<KeyValuePair<string, JsonNode>>? memberStack;
        [System.ThreadStatic] private static List<JsonNode>? itemStack;

        private JsonParser(JsonSource source, int start, int end, NameTable names)
        {
            this.source = source;
            text = source.Text;
            position = start;
            this.end = end;
            this.names = names;
        }

        /// <summary>
        /// Parses the one JSON value in <c>[start, end)</c> of <paramref name="source"/>; only
        /// whitespace may surround it. <paramref name="context"/> says what the text is, for errors.
        /// </summary>
        public static JsonNode ParseValue(JsonSource source, int start, int end, string context, NameTable? names = null)
        {
            var parser = new JsonParser(source, start, end, names ?? new NameTable());
            parser.SkipWhitespace();
            if (parser.position >= end) throw parser.ErrorAt(start, $"expected {context}, found no JSON at all");
            var value = parser.ParseTop();
            parser.SkipWhitespace();
            if (parser.position < end)
                throw parser.ErrorAt(parser.position, $"expected the end of {context} after its closing bracket, found {parser.Describe(parser.position)}");
            return value;
        }

        /// <summary>
        /// Parses the JSON value that starts at <paramref name="position"/> (after optional whitespace)
        /// and leaves <paramref name="position"/> just past it; text after it is not looked at.
        /// </summary>
        public static JsonNode ParseNext(JsonSource source, ref int position, int end, string context, NameTable names)
        {
            var parser = new JsonParser(source, position, end, names);
            parser.SkipWhitespace();
            if (parser.position >= end) throw parser.ErrorAt(parser.position, $"expected {context}, found {parser.Describe(parser.position)}");
            var value = parser.ParseTop();
            position = parser.position;
            return value;
        }

        /// <summary>
        /// Parses the JSON held in string <paramref name="holder"/> (legacy Shader Graph nests node
        /// and slot JSON in strings) and attaches it, so edits to it re-encode the string.
        /// </summary>
        public static JsonNode ParseNested(JsonString holder, string context, NameTable? names = null)
        {
            if (holder.Nested != null) return holder.Nested;
            var outer = holder.Source ?? new JsonSource(holder.Value, "(in memory)");
            var nestedSource = outer.Nest(holder.Value, holder.SourceOffset);
            var tree = ParseValue(nestedSource, 0, nestedSource.Text.Length, context, names);
            holder.SetNested(tree);
            return tree;
        }

        private JsonNode ParseTop()
        {
            try
            {
                return ParseAny(0);
            }
            finally
            {
                // After an error the stacks hold the partial containers; drop them.
                memberStack?.Clear();
                itemStack?.Clear();
            }
        }

        private JsonNode ParseAny(int depth)
        {
            char c = text[position];
            switch (c)
            {
                case '{': return ParseObject(depth);
                case '[': return ParseArray(depth);
                case '"': return ParseString();
                case 't': return ParseLiteral("true", JsonKind.True);
                case 'f': return ParseLiteral("false", JsonKind.False);
                case 'n': return ParseLiteral("null", JsonKind.Null);
                default:
                    if (c == '-' || (c >= '0' && c <= '9')) return ParseNumber();
                    throw ErrorAt(position, $"expected a JSON value, found {Describe(position)}");
            }
        }

        private JsonObject ParseObject(int depth)
        {
            if (depth >= MaxDepth) throw ErrorAt(position, $"expected JSON nested at most {MaxDepth} levels deep, found deeper nesting");
            int start = position++;
            var stack = memberStack ??= new List<KeyValuePair<string, JsonNode>>();
            int first = stack.Count;
            SkipWhitespace();
            if (Peek() == '}')
            {
                position++;
                return Finish(new JsonObject(new List<KeyValuePair<string, JsonNode>>(0)), start, depth);
            }
            while (true)
            {
                SkipWhitespace();
                if (Peek() != '"') throw ErrorAt(position, $"expected a member name in quotes, found {Describe(position)}");
                string name = ParseName();
                SkipWhitespace();
                if (Peek() != ':') throw ErrorAt(position, $"expected ':' after member name \"{name}\", found {Describe(position)}");
                position++;
                SkipWhitespace();
                if (position >= end) throw ErrorAt(position, $"expected the value of \"{name}\", found {Describe(position)}");
                stack.Add(new KeyValuePair<string, JsonNode>(name, ParseAny(depth + 1)));
                SkipWhitespace();
                char c = Peek();
                position++;
                if (c == ',') continue;
                if (c == '}') return Finish(new JsonObject(PopRange(stack, first)), start, depth);
                throw ErrorAt(position - 1, $"expected ',' or '}}' after the value of \"{name}\", found {Describe(position - 1)}");
            }
        }

        private JsonArray ParseArray(int depth)
        {
            if (depth >= MaxDepth) throw ErrorAt(position, $"expected JSON nested at most {MaxDepth} levels deep, found deeper nesting");
            int start = position++;
            var stack = itemStack ??= new List<JsonNode>();
            int first = stack.Count;
            SkipWhitespace();
            if (Peek() == ']')
            {
                position++;
                return Finish(new JsonArray(new List<JsonNode>(0)), start, depth);
            }
            while (true)
            {
                SkipWhitespace();
                if (position >= end) throw ErrorAt(position, $"expected an array element, found {Describe(position)}");
                stack.Add(ParseAny(depth + 1));
                SkipWhitespace();
                char c = Peek();
                position++;
                if (c == ',') continue;
                if (c == ']') return Finish(new JsonArray(PopRange(stack, first)), start, depth);
                throw ErrorAt(position - 1, $"expected ',' or ']' after an array element, found {Describe(position - 1)}");
            }
        }

        private static List<T> PopRange<T>(List<T> stack, int first)
        {
            var result = new List<T>(stack.Count - first);
            for (int i = first; i < stack.Count; i++) result.Add(stack[i]);
            stack.RemoveRange(first, stack.Count - first);
            return result;
        }

        private T Finish<T>(T node, int start, int depth) where T : JsonNode
        {
            node.SetSource(source, start, position - start, depth);
            return node;
        }

        private string ParseName()
        {
            int start = position;
            int close = ScanString();
            if (text.IndexOf('\\', start + 1, close - start - 1) >= 0)
                return JsonStringEscaper.Decode(text, start + 1, close - start - 1);
            return names.Get(text, start + 1, close - start - 1);
        }

        private JsonString ParseString()
        {
            int start = position;
            ScanString();
            var node = new JsonString();
            node.SetSource(source, start, position - start, 0);
            return node;
        }

        /// <summary>Moves past a string literal, checking its escapes; returns the offset of the closing quote.</summary>
        private int ScanString()
        {
            int start = position;
            // A plain loop: most strings are short keys and ids, and strings holding nested JSON
            // escape every few characters, so a vectorized search would restart too often to pay.
            for (int i = position + 1; i < end; i++)
            {
                char c = text[i];
                if (c == '"')
                {
                    position = i + 1;
                    return i;
                }
                if (c != '\\') continue;
                if (i + 1 >= end) break;
                char e = text[i + 1];
                if (e == 'u')
                {
                    for (int k = 2; k <= 5; k++)
                    {
                        if (i + k >= end || !IsHex(text[i + k]))
                            throw ErrorAt(i, "expected four hex digits after \\u");
                    }
                    i += 5;
                }
                else if (e == '"' || e == '\\' || e == '/' || e == 'b' || e == 'f' || e == 'n' || e == 'r' || e == 't')
                {
                    i++;
                }
                else
                {
                    throw ErrorAt(i, $"expected an escape such as \\n or \\\" after the backslash, found {Describe(i + 1)}");
                }
            }
            throw ErrorAt(start, "expected a closing '\"' for this string, found the end of the text");
        }

        private JsonNumber ParseNumber()
        {
            int start = position;
            int i = position;
            if (text[i] == '-') i++;
            int digits = CountDigits(i);
            if (digits == 0) throw ErrorAt(start, $"expected digits in this number, found {Describe(i)}");
            i += digits;
            if (i < end && text[i] == '.')
            {
                int fraction = CountDigits(i + 1);
                if (fraction == 0) throw ErrorAt(start, $"expected digits after the decimal point, found {Describe(i + 1)}");
                i += 1 + fraction;
            }
            if (i < end && (text[i] == 'e' || text[i] == 'E'))
            {
                int j = i + 1;
                if (j < end && (text[j] == '+' || text[j] == '-')) j++;
                int exponent = CountDigits(j);
                if (exponent == 0) throw ErrorAt(start, $"expected digits in the exponent, found {Describe(j)}");
                i = j + exponent;
            }
            position = i;
            var node = new JsonNumber();
            node.SetSource(source, start, i - start, 0);
            return node;
        }

        private int CountDigits(int from)
        {
            int i = from;
            while (i < end && text[i] >= '0' && text[i] <= '9') i++;
            return i - from;
        }

        private JsonLiteral ParseLiteral(string word, JsonKind kind)
        {
            if (end - position < word.Length || string.CompareOrdinal(text, position, word, 0, word.Length) != 0)
                throw ErrorAt(position, $"expected a JSON value, found {Describe(position)}");
            var node = JsonLiteral.Parsed(kind);
            node.SetSource(source, position, word.Length, 0);
            position += word.Length;
            return node;
        }

        private void SkipWhitespace()
        {
            while (position < end)
            {
                if (!IsWhitespace(text[position])) return;
                position++;
            }
        }

        private char Peek() => position < end ? text[position] : '\0';

        /// <summary>JSON whitespace: space, line feed, carriage return, tab.</summary>
        internal static bool IsWhitespace(char c) => c == ' ' || c == '\n' || c == '\r' || c == '\t';

        private static bool IsHex(char c) => (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');

        private string Describe(int offset)
        {
            if (offset >= end)
                return end < text.Length ? "the end of this object's text"
                    : source.EndsFile ? "the end of the file"
                    : "a blank line, where Unity ends an object";
            char c = text[offset];
            if (c < ' ' || c == 0x7f) return $"the control character U+{(int)c:X4}";
            return $"'{c}'";
        }

        private ShaderGraphFormatException ErrorAt(int offset, string problem)
        {
            // Past the end of a piece cut at a blank line: point at the blank line itself.
            if (offset >= text.Length && !source.EndsFile && text.Length > 0) offset = text.Length - 1;
            var (line, column) = source.FileLineColumn(offset);
            return new ShaderGraphFormatException(source.Origin, problem + source.Describe(offset), line, column);
        }
    }
}
