#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// A text that JSON nodes were parsed from: a whole file, or the decoded value of a JSON
    /// string that itself holds JSON (legacy Shader Graph nests node and slot JSON that way).
    /// It turns character offsets into the line and column a person can find in the file.
    /// </summary>
    public sealed class JsonSource
    {
        private int[]? lineStarts;

        /// <summary>A top-level text read from <paramref name="origin"/> (a file path).</summary>
        public JsonSource(string text, string origin) : this(text, origin, () => 1, true) { }

        /// <summary>
        /// A piece of a file: <paramref name="firstLine"/> gives the line it starts on (asked only
        /// for error messages); <paramref name="endsFile"/> tells whether the file ends where the
        /// piece does (else a blank line does).
        /// </summary>
        public JsonSource(string text, string origin, Func<int> firstLine, bool endsFile)
        {
            Text = text;
            Origin = origin;
            this.firstLine = new Lazy<int>(firstLine);
            EndsFile = endsFile;
        }

        private readonly Lazy<int> firstLine;

        private JsonSource(string text, JsonSource outer, int outerOffset)
        {
            Text = text;
            firstLine = new Lazy<int>(() => 1);
            EndsFile = true;
            Origin = outer.Origin;
            Outer = outer;
            OuterOffset = outerOffset;
        }

        /// <summary>The whole text.</summary>
        public string Text { get; }

        /// <summary>The line of the file the text starts on (1 for a whole file).</summary>
        public int FirstLine => firstLine.Value;

        /// <summary>False when the text is a piece of a file that a blank line ends (multi-JSON objects).</summary>
        public bool EndsFile { get; }

        /// <summary>The file the text comes from.</summary>
        public string Origin { get; }

        /// <summary>For nested JSON, the text holding the string literal it was decoded from.</summary>
        public JsonSource? Outer { get; }

        /// <summary>For nested JSON, the offset of that string literal in <see cref="Outer"/>.</summary>
        public int OuterOffset { get; }

        /// <summary>The source of JSON nested in the string literal at <paramref name="literalOffset"/> of this text.</summary>
        public JsonSource Nest(string decoded, int literalOffset) => new JsonSource(decoded, this, literalOffset);

        /// <summary>1-based line and column of a character offset in <see cref="Text"/>.</summary>
        public (int Line, int Column) LineColumn(int offset)
        {
            lineStarts ??= FindLineStarts(Text);
            int index = Array.BinarySearch(lineStarts, offset);
            if (index < 0) index = ~index - 1;
            return (index + FirstLine, offset - lineStarts[index] + 1);
        }

        /// <summary>
        /// The line and column in the file itself: for nested JSON, those of the string literal
        /// that holds it (the only place a person can find in an editor).
        /// </summary>
        public (int Line, int Column) FileLineColumn(int offset)
        {
            JsonSource source = this;
            while (source.Outer != null)
            {
                offset = source.OuterOffset;
                source = source.Outer;
            }
            return source.LineColumn(offset);
        }

        /// <summary>Describes a position for an error message, including the place inside nested JSON.</summary>
        public string Describe(int offset)
        {
            if (Outer == null) return "";
            var (line, column) = LineColumn(offset);
            return $" (line {line}, column {column} of the JSON nested in that string)";
        }

        private static int[] FindLineStarts(string text)
        {
            var starts = new List<int> { 0 };
            for (int i = 0; i < text.Length; i++)
                if (text[i] == '\n') starts.Add(i + 1);
            return starts.ToArray();
        }
    }
}
