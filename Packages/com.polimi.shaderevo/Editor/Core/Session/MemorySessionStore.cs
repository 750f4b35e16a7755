#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// A session kept in memory, for a simulated user who must be fast: the graphs stay as objects, nothing
    /// is serialised, and saved elites are only recorded. It keeps no committed copy of the state, so after
    /// a failed action the session cannot read itself back and refuses further actions. Its one writer is
    /// the process that holds it, so its lock is no lock.
    /// </summary>
    internal sealed class MemorySessionStore : ISessionStore
    {
        private readonly Dictionary<int, GraphDocument> graphs = new Dictionary<int, GraphDocument>();
        private readonly HashSet<string> saved = new HashSet<string>(StringComparer.Ordinal);
        private long revision;

        /// <summary>A store named <paramref name="name"/> (no folder is made).</summary>
        public MemorySessionStore(string name) => Folder = name;

        /// <inheritdoc />
        public string Folder { get; }

        /// <inheritdoc />
        public Action<string>? BeforeChange { get; set; }

        /// <inheritdoc />
        public IDisposable Lock() => NoLock.Instance;

        /// <inheritdoc />
        public long RevisionOnDisk() => revision;

        /// <inheritdoc />
        public string LivingPath(int id) => Path.Combine(Folder, "population", SessionStore.FileName(id));

        /// <inheritdoc />
        public void WriteState(SessionState state) => revision = ++state.Revision;

        /// <inheritdoc />
        public void Commit(SessionState state, IEnumerable<Individual> added)
        {
            foreach (var individual in added) graphs[individual.Id] = individual.Document!;
            revision = ++state.Revision;
        }

        /// <inheritdoc />
        public void Retire(int id)
        {
        }

        /// <inheritdoc />
        public void Restore(int id)
        {
        }

        /// <inheritdoc />
        public void Forget(int id) => graphs.Remove(id);

        /// <inheritdoc />
        public void DropHistoryCopy(int id)
        {
        }

        /// <inheritdoc />
        public GraphDocument LoadRecord(int id) =>
            graphs.TryGetValue(id, out var graph) ? graph : throw new EvolutionException($"the session {Folder} has no graph of #{id}");

        /// <inheritdoc />
        public SessionState Read() =>
            throw new EvolutionException($"the session {Folder} lives in memory and keeps no committed copy to read back");

        private sealed class NoLock : IDisposable
        {
            public static readonly NoLock Instance = new NoLock();

            public void Dispose()
            {
            }
        }

        /// <inheritdoc />
        public string StripPath(int variant) => Path.Combine(Folder, SessionStore.StripFolderName, SessionStore.StripFileName(variant));

        /// <inheritdoc />
        public void WriteStrip(IReadOnlyList<GraphDocument> strip)
        {
        }

        /// <inheritdoc />
        public string SaveElite(int id, string folder, GraphDocument graph)
        {
            for (int n = 0; ; n++)
            {
                string path = Path.Combine(Path.GetFullPath(folder), SessionStore.EliteName(id, n));
                if (saved.Add(path)) return path;
            }
        }
    }
}
