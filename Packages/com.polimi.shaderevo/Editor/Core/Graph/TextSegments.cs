#nullable enable
using System;
using System.Collections.Generic;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// Cuts a Shader Graph file after each blank line, the way Unity's multi-JSON reader finds its
    /// objects ("\n\n", or "\n\r\n" where the rest of the file has no "\n\n"), and decodes each piece
    /// on its own. Pieces stay small, so reading a large graph does not put one file-sized string on
    /// the large object heap; a legacy file (one object, no blank line) is one piece.
    /// </summary>
    internal static class TextSegments
    {
        private static readonly byte[] LfLf = { (byte)'\n', (byte)'\n' };
        private static readonly byte[] LfCrLf = { (byte)'\n', (byte)'\r', (byte)'\n' };

        /// <summary>The pieces of UTF-8 <paramref name="bytes"/> from <paramref name="start"/> on.</summary>
        public static List<JsonSource> FromBytes(byte[] bytes, int start, string origin)
        {
            var pieces = new List<JsonSource>();
            var ends = Ends(bytes.AsSpan(start));
            int from = start;
            for (int i = 0; i < ends.Count; i++)
            {
                int to = start + ends[i];
                int at = from;
                string text;
                try
                {
                    text = ShaderGraphText.StrictUtf8.GetString(bytes, from, to - from);
                }
                catch (DecoderFallbackException e)
                {
                    throw new ShaderGraphFormatException(origin, $"the file is not valid UTF-8 text (bad byte near byte offset {from + Math.Max(0, e.Index)}): expected UTF-8 JSON text", inner: e);
                }
                pieces.Add(new JsonSource(text, origin, () => 1 + CountLineFeeds(bytes.AsSpan(start, at - start)), i == ends.Count - 1));
                from = to;
            }
            return pieces;
        }

        /// <summary>The pieces of <paramref name="text"/>.</summary>
        public static List<JsonSource> FromText(string text, string origin)
        {
            var pieces = new List<JsonSource>();
            int from = 0;
            while (true)
            {
                int separator = text.IndexOf("\n\n", from, StringComparison.Ordinal);
                int width = 2;
                if (separator < 0)
                {
                    separator = text.IndexOf("\n\r\n", from, StringComparison.Ordinal);
                    width = 3;
                }
                int to = separator < 0 ? text.Length : separator + width;
                int at = from;
                pieces.Add(new JsonSource(text.Substring(from, to - from), origin, () => 1 + CountLineFeeds(text.AsSpan(0, at)), to == text.Length));
                if (to == text.Length) return pieces;
                from = to;
            }
        }

        /// <summary>End offsets of the pieces (each just past its blank line; the last at the end).</summary>
        private static List<int> Ends(ReadOnlySpan<byte> bytes)
        {
            var ends = new List<int>();
            int from = 0;
            bool crlf = false;
            while (true)
            {
                int separator = crlf ? -1 : bytes.Slice(from).IndexOf(LfLf);
                int width = 2;
                if (separator < 0)
                {
                    // No "\n\n" in the rest of the file: Unity then cuts at "\n\r\n" (Windows line endings).
                    crlf = true;
                    separator = bytes.Slice(from).IndexOf(LfCrLf);
                    width = 3;
                }
                int to = separator < 0 ? bytes.Length : from + separator + width;
                ends.Add(to);
                if (to == bytes.Length) break;
                from = to;
            }
            return ends;
        }

        private static int CountLineFeeds(ReadOnlySpan<byte> bytes)
        {
            int lines = 0;
            foreach (byte b in bytes)
                if (b == '\n') lines++;
            return lines;
        }

        private static int CountLineFeeds(ReadOnlySpan<char> text)
        {
            int lines = 0;
            foreach (char c in text)
                if (c == '\n') lines++;
            return lines;
        }
    }
}
