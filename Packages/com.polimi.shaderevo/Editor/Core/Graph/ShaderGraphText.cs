#nullable enable
using System;
using System.Buffers;
using System.Text;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// Bytes to text and back for Shader Graph files: UTF-8, with or without a byte order mark
    /// (Unity accepts one and never writes one). Anything else is rejected with the offset of the
    /// first bad byte, so binary garbage gives a clear error instead of a confusing JSON one.
    /// </summary>
    public static class ShaderGraphText
    {
        /// <summary>UTF-8 without a byte order mark that fails on invalid bytes instead of replacing them.</summary>
        internal static readonly UTF8Encoding StrictUtf8 = new UTF8Encoding(false, true);

        /// <summary>
        /// Checks a file's bytes before they are decoded and returns where the text starts (after a
        /// byte order mark, which <paramref name="byteOrderMark"/> reports). UTF-16 and binary data
        /// are rejected here; invalid UTF-8 is found while decoding.
        /// </summary>
        public static int ContentStart(byte[] bytes, string path, out bool byteOrderMark)
        {
            byteOrderMark = bytes.Length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF;
            if (!byteOrderMark && bytes.Length >= 2 && ((bytes[0] == 0xFF && bytes[1] == 0xFE) || (bytes[0] == 0xFE && bytes[1] == 0xFF)))
                throw new ShaderGraphFormatException(path, "the file is UTF-16 text: expected UTF-8, as Unity writes Shader Graph files", 1, 1);
            int start = byteOrderMark ? 3 : 0;
            int nul = bytes.AsSpan(start).IndexOf((byte)0);
            if (nul >= 0)
                throw new ShaderGraphFormatException(path, $"the file holds binary data (a NUL byte at byte offset {start + nul}): expected UTF-8 JSON text");
            return start;
        }

        /// <summary>Encodes <paramref name="text"/> as UTF-8 piece by piece, never as one string, with a byte order mark when asked.</summary>
        public static byte[] Encode(StringBuilder text, bool byteOrderMark)
        {
            const int Piece = 8192;
            var buffer = ArrayPool<char>.Shared.Rent(Piece);
            try
            {
                int length = 0;
                for (int at = 0, count; at < text.Length; at += count)
                {
                    count = NextPiece(text, at, buffer, Piece);
                    length += StrictUtf8.GetByteCount(buffer.AsSpan(0, count));
                }
                int start = byteOrderMark ? 3 : 0;
                var bytes = new byte[start + length];
                if (byteOrderMark)
                {
                    bytes[0] = 0xEF;
                    bytes[1] = 0xBB;
                    bytes[2] = 0xBF;
                }
                int written = start;
                for (int at = 0, count; at < text.Length; at += count)
                {
                    count = NextPiece(text, at, buffer, Piece);
                    written += StrictUtf8.GetBytes(buffer.AsSpan(0, count), bytes.AsSpan(written));
                }
                return bytes;
            }
            finally
            {
                ArrayPool<char>.Shared.Return(buffer);
            }
        }

        /// <summary>Copies the piece of <paramref name="text"/> from <paramref name="at"/> into <paramref name="buffer"/>, never splitting a character pair; returns its length.</summary>
        private static int NextPiece(StringBuilder text, int at, char[] buffer, int piece)
        {
            int count = Math.Min(piece, text.Length - at);
            if (at + count < text.Length && char.IsHighSurrogate(text[at + count - 1])) count--;
            text.CopyTo(at, buffer.AsSpan(0, count), count);
            return count;
        }
    }
}
