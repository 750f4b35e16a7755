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
    /// the same folder, which is then renamed over the target, so a reader, or a process killed at any
    /// moment, sees the old file or the new one. Writes of files the user keeps are also flushed to
    /// disk before the rename, so they survive a power cut too; a session's working files need not be
    /// (<see cref="WriteAllBytes(IReadOnlyList{ValueTuple{string, byte[]}}, bool)"/>).
    /// </summary>
    public static class AtomicFile
    {
        /// <summary>Replaces (or creates) <paramref name="path"/> with <paramref name="bytes"/>, flushed to disk.</summary>
        public static void WriteAllBytes(string path, byte[] bytes) => Write(new[] { (path, bytes) }, true, true);

        /// <summary>
        /// Replaces (or creates) each file of <paramref name="files"/>, each atomically, renamed into place in
        /// order once all are written. When <paramref name="flush"/>, all are flushed to disk first, together,
        /// which costs about one flush rather than one per file; otherwise they reach the disk when the system
        /// writes them back, as an editor's saves do (a flush costs more than reading a median graph on some disks).
        /// </summary>
        public static void WriteAllBytes(IReadOnlyList<(string Path, byte[] Bytes)> files, bool flush) => Write(files, true, flush);

        /// <summary>
        /// Creates <paramref name="path"/> with <paramref name="bytes"/>, flushed to disk; an <see cref="IOException"/>
        /// when it exists (even if it appears while writing): never overwrites.
        /// </summary>
        public static void CreateNew(string path, byte[] bytes) => Write(new[] { (path, bytes) }, false, true);

        private static void Write(IReadOnlyList<(string Path, byte[] Bytes)> files, bool replace, bool flush)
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
                if (flush)
                {
                    if (streams.Length == 1) streams[0]!.Flush(true);
                    else Parallel.For(0, streams.Length, i => streams[i]!.Flush(true));
                }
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
