#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// A session folder on disk: <c>population.json</c>, one <c>.shadergraph</c> per member in
    /// <c>population/</c>, and the files of removed individuals in <c>.history/</c> (kept for undo;
    /// Unity ignores dot folders, so they are never imported). Every write is atomic, and an action
    /// is committed by the one write of <c>population.json</c>: what comes before it only adds
    /// files, what comes after only tidies, so a crash or kill at any point leaves the previous or
    /// the next state, which <see cref="Read"/> completes. The session's files are not flushed to disk
    /// at each action (the system writes them back within seconds, as it does Unity's own saves): a
    /// flush would cost a step more than reading its parents, for every thumb and step of a session.
    /// </summary>
    internal sealed class SessionStore : ISessionStore
    {
        /// <summary>The population file's name.</summary>
        public const string PopulationFileName = "population.json";

        private static readonly Regex IndividualFile = new Regex(@"^individual-(\d+)\.shadergraph$", RegexOptions.CultureInvariant);

        public SessionStore(string folder)
        {
            Folder = FullFolderPath(folder);
            LivingFolder = Path.Combine(Folder, "population");
            HistoryFolder = Path.Combine(Folder, ".history");
        }

        public string Folder { get; }

        public string LivingFolder { get; }

        public string HistoryFolder { get; }

        public string PopulationFile => Path.Combine(Folder, PopulationFileName);

        /// <inheritdoc />
        public Action<string>? BeforeChange { get; set; }

        /// <summary>The full path of a folder without a trailing separator: "DIR/", as shells complete it, names DIR itself.</summary>
        public static string FullFolderPath(string folder)
        {
            string full = Path.GetFullPath(folder);
            int root = (Path.GetPathRoot(full) ?? "").Length;
            while (full.Length > root && (full[full.Length - 1] == Path.DirectorySeparatorChar || full[full.Length - 1] == Path.AltDirectorySeparatorChar))
                full = full.Substring(0, full.Length - 1);
            return full;
        }

        public static string FileName(int id) => $"individual-{id:D4}.shadergraph";

        /// <summary>The folder of the refine strip's variants, beside <c>population/</c>.</summary>
        public const string StripFolderName = "refine";

        /// <summary>The file name of a refine strip's variant <paramref name="variant"/> (from 1).</summary>
        public static string StripFileName(int variant) => $"variant-{variant}.shadergraph";

        /// <inheritdoc />
        public string StripPath(int variant) => Path.Combine(Folder, StripFolderName, StripFileName(variant));

        /// <inheritdoc />
        public void WriteStrip(IReadOnlyList<GraphDocument> strip)
        {
            string folder = Path.Combine(Folder, StripFolderName);
            if (strip.Count > 0)
            {
                Directory.CreateDirectory(folder);
                Change("write the refine strip");
                AtomicFile.WriteAllBytes(strip.Select((graph, i) => (StripPath(i + 1), graph.ToBytes())).ToList(), flush: false);
            }
            if (!Directory.Exists(folder)) return;
            // Variants past the strip's end (a smaller strip, or none) go, with Unity's .meta files.
            foreach (var file in Directory.EnumerateFiles(folder, "variant-*.shadergraph").ToList())
                if (!Enumerable.Range(1, strip.Count).Any(n => Path.GetFileName(file) == StripFileName(n))) DeleteWithMeta(file);
            if (strip.Count == 0 && !Directory.EnumerateFileSystemEntries(folder).Any(f => !f.EndsWith(".meta", StringComparison.Ordinal)))
            {
                foreach (var meta in Directory.EnumerateFiles(folder).ToList()) File.Delete(meta);
                Directory.Delete(folder);
                if (File.Exists(folder + ".meta")) File.Delete(folder + ".meta");
            }
        }

        /// <summary>The <paramref name="n"/>th name for member <paramref name="id"/>'s saved elite: Unity's own convention for a free name ("Name", "Name 1", ...).</summary>
        public static string EliteName(int id, int n) => $"ShaderEvo {id:D4}{(n == 0 ? "" : " " + n)}.shadergraph";

        /// <inheritdoc />
        public string SaveElite(int id, string folder, GraphDocument graph)
        {
            Directory.CreateDirectory(folder);
            byte[] bytes = graph.ToBytes();
            for (int n = 0; ; n++)
            {
                string path = Path.Combine(folder, EliteName(id, n));
                if (File.Exists(path)) continue;
                try
                {
                    Change("save " + Path.GetFileName(path));
                    AtomicFile.CreateNew(path, bytes);
                    return path;
                }
                catch (IOException) when (File.Exists(path))
                {
                }
            }
        }

        public string LivingPath(int id) => Path.Combine(LivingFolder, FileName(id));

        public string HistoryPath(int id) => Path.Combine(HistoryFolder, FileName(id));

        /// <summary>Takes the session's one-writer lock (<see cref="SessionLock"/>), waiting up to <see cref="LockWait"/> for another writer.</summary>
        public IDisposable Lock() => SessionLock.Acquire(Folder, LockWait);

        /// <summary>How long <see cref="Lock"/> waits for another writer (tests shorten it).</summary>
        internal TimeSpan LockWait { get; set; } = SessionLock.DefaultWait;

        /// <summary>The revision of the committed <c>population.json</c> (<see cref="SessionState.Revision"/>).</summary>
        public long RevisionOnDisk()
        {
            try
            {
                using var text = new StreamReader(PopulationFile, Encoding.UTF8, detectEncodingFromByteOrderMarks: true);
                return SessionFile.Revision(text, PopulationFile, () => File.ReadAllText(PopulationFile, Encoding.UTF8));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new EvolutionException($"{PopulationFile}: cannot be read: {e.Message}", e);
            }
        }

        /// <summary>Commits <paramref name="state"/>.</summary>
        public void WriteState(SessionState state) => Commit(state, Array.Empty<Individual>());

        /// <summary>
        /// Writes the graphs of new members and then commits <paramref name="state"/> that names them:
        /// every file is written before any is renamed into place, and <c>population.json</c> is renamed
        /// last, so the commit never names a graph that is not there. The commit is refused when
        /// <c>population.json</c> is no longer the revision <paramref name="state"/> was read from.
        /// </summary>
        /// <exception cref="EvolutionException">Another writer committed since <paramref name="state"/> was read.</exception>
        public void Commit(SessionState state, IEnumerable<Individual> added)
        {
            Directory.CreateDirectory(LivingFolder);
            var files = new List<(string, byte[])>();
            foreach (var individual in added)
            {
                Change("write " + FileName(individual.Id));
                files.Add((LivingPath(individual.Id), individual.Document!.ToBytes()));
            }
            Change("write " + PopulationFileName);
            RequireRevision(state.Revision);
            state.Revision++;
            files.Add((PopulationFile, StateBytes(state)));
            AtomicFile.WriteAllBytes(files, flush: false);
        }

        /// <summary>
        /// Refuses a commit over another writer's (one that did not take the lock: an older ShaderEvo,
        /// a runtime whose exclusive open is no lock between processes, a hand edit). A new session,
        /// still without its file, is at revision 0.
        /// </summary>
        private void RequireRevision(long read)
        {
            long onDisk = File.Exists(PopulationFile) ? RevisionOnDisk() : 0;
            if (onDisk != read)
                throw new EvolutionException($"{PopulationFile} changed since this view of the session read it (revision {onDisk} on disk, {read} read): " +
                    "another program wrote the session meanwhile; nothing was written over it, open the session again");
        }

        private static byte[] StateBytes(SessionState state) => new UTF8Encoding(false).GetBytes(SessionFile.Write(state));

        /// <summary>Moves a removed individual's file (and Unity's .meta beside it) into the history folder.</summary>
        public void Retire(int id)
        {
            Directory.CreateDirectory(HistoryFolder);
            if (File.Exists(HistoryPath(id))) DeleteWithMeta(LivingPath(id));
            else MoveWithMeta(LivingPath(id), HistoryPath(id));
        }

        /// <summary>Copies a removed individual's file back among the members (before the commit of an undo).</summary>
        public void Restore(int id)
        {
            Directory.CreateDirectory(LivingFolder);
            if (!File.Exists(HistoryPath(id)))
                throw new EvolutionException($"the session in {Folder} is damaged: the graph of removed individual #{id} ({HistoryPath(id)}) is missing, so it cannot be restored");
            Change("restore " + FileName(id));
            AtomicFile.WriteAllBytes(new[] { (LivingPath(id), File.ReadAllBytes(HistoryPath(id))) }, flush: false);
            if (File.Exists(HistoryPath(id) + ".meta") && !File.Exists(LivingPath(id) + ".meta"))
                AtomicFile.WriteAllBytes(new[] { (LivingPath(id) + ".meta", File.ReadAllBytes(HistoryPath(id) + ".meta")) }, flush: false);
        }

        /// <summary>Deletes every file of an individual that no longer exists (undone offspring).</summary>
        public void Forget(int id)
        {
            DeleteWithMeta(LivingPath(id));
            DeleteWithMeta(HistoryPath(id));
        }

        /// <summary>Deletes the history copy of a restored member.</summary>
        public void DropHistoryCopy(int id) => DeleteWithMeta(HistoryPath(id));

        /// <summary>The graph of recorded individual <paramref name="id"/>, a member's or, once removed, its history copy.</summary>
        /// <exception cref="EvolutionException">Neither file is there, or the graph cannot be read.</exception>
        public GraphDocument LoadRecord(int id)
        {
            string path = File.Exists(LivingPath(id)) ? LivingPath(id) : HistoryPath(id);
            if (!File.Exists(path)) throw new EvolutionException($"the session in {Folder} is damaged: the graph of #{id} ({HistoryPath(id)}) is missing");
            try
            {
                return GraphDocument.Load(path);
            }
            catch (ShaderGraphFormatException e)
            {
                throw new EvolutionException($"the session in {Folder} is damaged: {e.Message}", e);
            }
        }

        /// <summary>Reads the session, finishes any interrupted action's tidying, and loads the members' graphs.</summary>
        public SessionState Read()
        {
            if (!Directory.Exists(Folder)) throw new EvolutionException($"{Folder}: no such session folder");
            if (!File.Exists(PopulationFile))
                throw new EvolutionException($"{Folder} is not a ShaderEvo session: it has no {PopulationFileName} (make one with shaderevo init)");
            string text;
            try
            {
                text = File.ReadAllText(PopulationFile, Encoding.UTF8);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new EvolutionException($"{PopulationFile}: cannot be read: {e.Message}", e);
            }
            var state = SessionFile.Read(text, PopulationFile);
            Tidy(state);
            foreach (var member in state.Population.Members)
            {
                try
                {
                    member.Document = GraphDocument.Load(LivingPath(member.Id));
                }
                catch (ShaderGraphFormatException e)
                {
                    throw new EvolutionException($"the session in {Folder} is damaged: {e.Message}", e);
                }
            }
            return state;
        }

        /// <summary>
        /// Makes the folders agree with the committed state: members' files in place (copied back from
        /// the history after an interrupted undo), removed individuals' files in the history,
        /// uncommitted or undone individuals' files and stray temporary files gone. Touches only
        /// files named as ShaderEvo names them.
        /// </summary>
        private void Tidy(SessionState state)
        {
            var population = state.Population;
            var members = new HashSet<int>(population.Members.Select(m => m.Id));
            foreach (var (id, path) in Individuals(LivingFolder))
            {
                if (members.Contains(id)) continue;
                if (population.Record(id) == null) DeleteWithMeta(path);
                else Retire(id);
            }
            foreach (var (id, path) in Individuals(HistoryFolder))
                if (population.Record(id) == null || (members.Contains(id) && File.Exists(LivingPath(id)))) DeleteWithMeta(path);
            foreach (var id in members)
            {
                if (File.Exists(LivingPath(id))) continue;
                if (File.Exists(HistoryPath(id)))
                {
                    Restore(id);
                    DropHistoryCopy(id);
                }
                else throw new EvolutionException($"the session in {Folder} is damaged: the graph of member #{id} ({LivingPath(id)}) is missing");
            }
            foreach (var folder in new[] { Folder, LivingFolder, HistoryFolder })
                if (Directory.Exists(folder))
                    foreach (var temp in Directory.GetFiles(folder, ".*.tmp"))
                    {
                        Change("delete " + Path.GetFileName(temp));
                        File.Delete(temp);
                    }
        }

        private static IEnumerable<(int Id, string Path)> Individuals(string folder)
        {
            if (!Directory.Exists(folder)) yield break;
            foreach (var path in Directory.GetFiles(folder).OrderBy(p => p, StringComparer.Ordinal))
            {
                var match = IndividualFile.Match(Path.GetFileName(path));
                if (match.Success && int.TryParse(match.Groups[1].Value, out int id)) yield return (id, path);
            }
        }

        private void MoveWithMeta(string from, string to)
        {
            if (!File.Exists(from)) return;
            Change($"move {Path.GetFileName(from)}");
            File.Move(from, to);
            if (!File.Exists(from + ".meta")) return;
            if (File.Exists(to + ".meta")) File.Delete(from + ".meta");
            else File.Move(from + ".meta", to + ".meta");
        }

        private void DeleteWithMeta(string path)
        {
            if (!File.Exists(path) && !File.Exists(path + ".meta")) return;
            Change("delete " + Path.GetFileName(path));
            if (File.Exists(path)) File.Delete(path);
            if (File.Exists(path + ".meta")) File.Delete(path + ".meta");
        }

        private void Change(string what) => BeforeChange?.Invoke(what);
    }
}
