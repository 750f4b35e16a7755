#nullable enable
using System;
using System.IO;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// Whole-file writes that never leave a half-written file: the bytes go to a temporary file in
    /// the same folder, are flushed to disk, and the temporary file is then renamed over the target.
    /// </summary>
    public static class AtomicFile
    {
        /// <summary>Replaces (or creates) <paramref name="path"/> with <paramref name="bytes"/>.</summary>
        public static void WriteAllBytes(string path, byte[] bytes) => Write(path, bytes, true);

        /// <summary>
        /// Creates <paramref name="path"/> with <paramref name="bytes"/>; an <see cref="IOException"/>
        /// when it exists (even if it appears while writing): never overwrites.
        /// </summary>
        public static void CreateNew(string path, byte[] bytes) => Write(path, bytes, false);

        private static void Write(string path, byte[] bytes, bool replace)
        {
            string full = Path.GetFullPath(path);
            string folder = Path.GetDirectoryName(full) ?? ".";
            string temp = Path.Combine(folder, "." + Path.GetFileName(full) + "." + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp");
            try
            {
                using (var stream = new FileStream(temp, FileMode.CreateNew, FileAccess.Write, FileShare.None))
                {
                    stream.Write(bytes, 0, bytes.Length);
                    stream.Flush(true);
                }
                if (replace && File.Exists(full)) File.Replace(temp, full, null);
                else File.Move(temp, full);
            }
            finally
            {
                if (File.Exists(temp)) File.Delete(temp);
            }
        }
    }
}
