#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.ExceptionServices;
using System.Threading.Tasks;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// Whole-file writes that never leave a half-written file: the bytes go to a temporary file in
    /// the same folder, are flushed to disk, and the temporary file is then renamed over the target.
    /// </summary>
    public static class AtomicFile
    {
        /// <summary>Replaces (or creates) <paramref name="path"/> with <paramref name="bytes"/>.</summary>
        public static void WriteAllBytes(string path, byte[] bytes) => Write(new[] { (path, bytes) }, true);

        /// <summary>
        /// Replaces (or creates) each file of <paramref name="files"/>, each atomically as <see cref="WriteAllBytes(string, byte[])"/>
        /// does, in order. Their flushes to disk run together, which costs about one flush rather than one per file.
        /// </summary>
        public static void WriteAllBytes(IReadOnlyList<(string Path, byte[] Bytes)> files) => Write(files, true);

        /// <summary>
        /// Creates <paramref name="path"/> with <paramref name="bytes"/>; an <see cref="IOException"/>
        /// when it exists (even if it appears while writing): never overwrites.
        /// </summary>
        public static void CreateNew(string path, byte[] bytes) => Write(new[] { (path, bytes) }, false);

        private static void Write(IReadOnlyList<(string Path, byte[] Bytes)> files, bool replace)
        {
            var targets = new string[files.Count];
            var temps = new string?[files.Count];
            var streams = new FileStream?[files.Count];
            try
            {
                for (int i = 0; i < files.Count; i++)
                {
                    targets[i] = Path.GetFullPath(files[i].Path);
                    string folder = Path.GetDirectoryName(targets[i]) ?? ".";
                    temps[i] = Path.Combine(folder, "." + Path.GetFileName(targets[i]) + "." + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp");
                    streams[i] = new FileStream(temps[i]!, FileMode.CreateNew, FileAccess.Write, FileShare.None);
                    streams[i]!.Write(files[i].Bytes, 0, files[i].Bytes.Length);
                }
                if (streams.Length == 1) streams[0]!.Flush(true);
                else Parallel.For(0, streams.Length, i => streams[i]!.Flush(true));
                for (int i = 0; i < streams.Length; i++)
                {
                    streams[i]!.Dispose();
                    streams[i] = null;
                }
                for (int i = 0; i < files.Count; i++)
                {
                    if (replace && File.Exists(targets[i])) File.Replace(temps[i]!, targets[i], null);
                    else File.Move(temps[i]!, targets[i]);
                    temps[i] = null;
                }
            }
            catch (AggregateException flushing)
            {
                // A failed flush is reported as itself, as a single file's write reports it.
                ExceptionDispatchInfo.Capture(flushing.InnerExceptions[0]).Throw();
                throw;
            }
            finally
            {
                foreach (var stream in streams) stream?.Dispose();
                foreach (var temp in temps)
                    if (temp != null && File.Exists(temp)) File.Delete(temp);
            }
        }
    }
}
