#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Tests.Support
{
    /// <summary>Byte comparisons for failure messages.</summary>
    internal static class Bytes
    {
        /// <summary>Index of the first differing byte, or -1 when equal.</summary>
        public static int FirstDifference(byte[] a, byte[] b)
        {
            int n = Math.Min(a.Length, b.Length);
            for (int i = 0; i < n; i++)
                if (a[i] != b[i]) return i;
            return a.Length == b.Length ? -1 : n;
        }
    }
}
