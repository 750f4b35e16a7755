#nullable enable
using System;
using System.IO;
using System.Text;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>Reads a file into the model and writes it back in memory, comparing the bytes.</summary>
    public static class RoundTrip
    {
        /// <summary>Checks one file.</summary>
        public static RoundTripResult Check(string path)
        {
            byte[] original;
            try
            {
                original = File.ReadAllBytes(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return new RoundTripResult(path, RoundTripOutcome.Unreadable, $"{path}: cannot be read: {e.Message}");
            }
            byte[] written;
            try
            {
                written = GraphDocument.FromBytes(original, path).ToBytes();
            }
            catch (ShaderGraphFormatException e)
            {
                return new RoundTripResult(path, RoundTripOutcome.Unreadable, e.Message);
            }
            if (Same(original, written)) return new RoundTripResult(path, RoundTripOutcome.Identical, "");
            return new RoundTripResult(path, RoundTripOutcome.Changed, FirstDifferingLine(original, written));
        }

        private static bool Same(byte[] a, byte[] b) => a.AsSpan().SequenceEqual(b);

        /// <summary>"line N: expected ... / written ..." for the first line that differs.</summary>
        public static string FirstDifferingLine(byte[] original, byte[] written)
        {
            var utf8 = new UTF8Encoding(false, false);
            string[] a = utf8.GetString(original).Split('\n');
            string[] b = utf8.GetString(written).Split('\n');
            int n = Math.Min(a.Length, b.Length);
            for (int i = 0; i < n; i++)
                if (a[i] != b[i]) return $"line {i + 1}: file has {Quote(a[i])}, written {Quote(b[i])}";
            if (a.Length == b.Length) return "no line differs";
            return a.Length > b.Length
                ? $"line {n + 1}: file has {Quote(a[n])}, written text ends"
                : $"line {n + 1}: file ends, written {Quote(b[n])}";
        }

        private static string Quote(string line)
        {
            line = line.Replace("\r", "\\r");
            return "\"" + (line.Length > 160 ? line.Substring(0, 160) + "..." : line) + "\"";
        }
    }
}
