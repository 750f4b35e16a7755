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

        /// <summary>Encodes text as UTF-8, with a byte order mark when asked.</summary>
        public static byte[] Encode(string text, bool byteOrderMark) => Encode(new StringBuilder(text), byteOrderMark);

        /// <summary>Encodes <paramref name="text"/> as UTF-8 piece by piece, never as one string, with a byte order mark when asked.</summary>
        public static byte[] Encode(StringBuilder text, bool byteOrderMark)
        {
            const int Piece = 8192;
            var buffer = ArrayPool<char>.Shared.Rent(Piece);
            try
            {
                // A character pair may be split between two pieces: the encoder carries its first half over.
                var encoder = StrictUtf8.GetEncoder();
                int length = 0;
                for (int i = 0; i < text.Length; i += Piece)
                {
                    int count = Math.Min(Piece, text.Length - i);
                    text.CopyTo(i, buffer.AsSpan(0, count), count);
                    length += encoder.GetByteCount(buffer.AsSpan(0, count), i + count == text.Length);
                }
                int start = byteOrderMark ? 3 : 0;
                var bytes = new byte[start + length];
                if (byteOrderMark)
                {
                    bytes[0] = 0xEF;
                    bytes[1] = 0xBB;
                    bytes[2] = 0xBF;
                }
                encoder.Reset();
                int at = start;
                for (int i = 0; i < text.Length; i += Piece)
                {
                    int count = Math.Min(Piece, text.Length - i);
                    text.CopyTo(i, buffer.AsSpan(0, count), count);
                    at += encoder.GetBytes(buffer.AsSpan(0, count), bytes.AsSpan(at), i + count == text.Length);
                }
                return bytes;
            }
            finally
            {
                ArrayPool<char>.Shared.Return(buffer);
            }
        }
    }
}
