#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preference;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Textures;
using Polimi.ShaderEvo.Core.Upgrade;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// An interactive evolution session living in its folder: what the editor window and the
    /// <c>shaderevo</c> commands call. Every action is saved before it returns (see
    /// <see cref="SessionStore"/> for how a crash is survived); seed files are only read. An action
    /// holds the session's lock (<see cref="SessionLock"/>) from reading to commit, and first reads the
    /// session again if another writer committed since this view read it, so it applies to what is there.
    /// </summary>
    public sealed partial class EvolutionSession
    {
        private readonly IBreedingScheme scheme;
        private readonly PreferenceScreen screen;
        private readonly IReadOnlyList<GraphDocument> grafts;
        private SessionState state;
        private bool broken;
        private IReadOnlyList<GraphDocument>? library;

        private EvolutionSession(ISessionStore store, SessionState state, NodeCatalog catalog, PreviewJudge judge, IReadOnlyList<GraphDocument> grafts)
        {
            Store = store;
            this.state = state;
            this.grafts = grafts;
            screen = new PreferenceScreen(judge, () => SessionHistory.Screens(this.state), Store.LoadRecord);
            scheme = BreedingSchemes.For(state.Settings.Mode, catalog, judge, Library, screen);
        }

        internal ISessionStore Store { get; }

        /// <summary>The session folder (full path).</summary>
        public string Folder => Store.Folder;

        /// <summary>The session's algorithm (chosen from its mode when it started): what its choices and votes mean.</summary>
        public IBreedingScheme Scheme => scheme;

        /// <summary>A copy of the settings.</summary>
        public EvolutionSettings Settings => state.Settings.Clone();

        /// <summary>Steps taken (and not undone).</summary>
        public int Step => state.Population.Step;

        /// <summary>The members, in the order the window shows them.</summary>
        public IReadOnlyList<Individual> Members => state.Population.Members;

        /// <summary>Every individual the session has had, removed ones included, by id.</summary>
        public IReadOnlyCollection<Individual> Records => state.Population.Records;

        /// <summary>What each step did, oldest first: step 0 is the first population; undone steps are gone.</summary>
        public IReadOnlyList<StepOutcome> Steps => state.Steps;

        /// <summary>
        /// Whether the preference model pre-screens steps (<see cref="SteadyOptions.Screen"/>) and how confident it is now
        /// (<see cref="ModelConfidence"/>; null while screening is off, as it costs a preview of every individual voted on).
        /// </summary>
        public ScreeningStatus Screening =>
            new ScreeningStatus(state.Settings.ScreenInEffect, state.Settings.ScreenInEffect == null ? null : screen.Confidence(state.Population));

        /// <summary>The session's screens as the preference model reads them (<see cref="SessionHistory"/>), the current one last.</summary>
        internal IReadOnlyList<ScreenRecord> Screens => SessionHistory.Screens(state);

        /// <summary>The preferences the session's screens imply now (<see cref="ImpliedPreferences"/>), oldest screen first.</summary>
        internal IReadOnlyList<PairwisePreference> Preferences => ImpliedPreferences.Of(Screens);

        /// <summary>Whether there is a step to undo.</summary>
        public bool CanUndo => state.Undo.Count > 0;

        /// <summary>
        /// Starts a session in <paramref name="folder"/> (which must not exist, or be empty): seeded from
        /// <paramref name="seedFiles"/> (legacy graphs are upgraded in memory; the files are only read)
        /// or random, as <paramref name="settings"/> say. The folder appears complete or not at all.
        /// Previews for the preview check use <paramref name="resources"/> (the project's textures and sub-graphs).
        /// Seed paths are read from the file <paramref name="seedFile"/> gives for each when given (the file
        /// of an asset path, as Unity resolves it) and recorded as given, so the session file holds no absolute path.
        /// </summary>
        public static EvolutionSession Create(string folder, EvolutionSettings settings, IReadOnlyList<string> seedFiles, NodeCatalog? catalog = null,
            PreviewResources? resources = null, Func<string, string>? seedFile = null)
        {
            catalog ??= NodeCatalog.Default;
            string full = SessionStore.FullFolderPath(folder);
            if (File.Exists(full)) throw new EvolutionException($"{full} is a file; a session needs a folder of its own");
            if (Directory.Exists(full) && Directory.EnumerateFileSystemEntries(full).Any())
                throw new EvolutionException($"{full} already holds files; a session needs a new or empty folder");
            if (settings.Start == StartMode.Seeded && seedFiles.Count == 0) throw new EvolutionException("a seeded session needs at least one seed graph");
            if (settings.Start == StartMode.Random && seedFiles.Count > 0) throw new EvolutionException("a random session takes no seed graphs");

            var validator = new GraphValidator(catalog);
            // Seeds are recorded by the path as given: the same commands give the same session file.
            var seeds = seedFiles.Select(path => (SeedLoader.Load(seedFile == null ? path : seedFile(path), validator), path.Replace('\\', '/'))).ToList();
            var judge = new PreviewJudge(resources);
            var newState = First(settings, seeds, catalog, judge, Array.Empty<GraphDocument>());

            // Built beside the target and renamed into place: an interrupted start leaves no half session.
            string parent = Path.GetDirectoryName(full) ?? throw new EvolutionException($"{full}: a session cannot be a drive's root");
            Directory.CreateDirectory(parent);
            bool hadEmptyFolder = Directory.Exists(full);
            string building = Path.Combine(parent, "." + Path.GetFileName(full) + "." + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp");
            try
            {
                var store = new SessionStore(building);
                store.Commit(newState, newState.Population.Members);
                if (Directory.Exists(full)) Directory.Delete(full);
                Directory.Move(building, full);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                if (Directory.Exists(building)) Directory.Delete(building, true);
                if (hadEmptyFolder && !Directory.Exists(full)) Directory.CreateDirectory(full);
                throw new EvolutionException($"cannot create the session in {full}: {e.Message}", e);
            }
            // Reopened: the members are then the documents of the session's own files, and the folder is known to open.
            return OpenWith(full, catalog, judge);
        }

        /// <summary>
        /// Starts a session that lives in memory, named <paramref name="name"/>, for a simulated user: the same
        /// actions as a session in a folder, with nothing written (saved elites are only recorded), and no
        /// recovery from a failed action (the session then refuses further actions). Previews for the preview
        /// check are rendered by <paramref name="judge"/>; the baseline also grafts from <paramref name="grafts"/>
        /// besides the seeds (the original tool shipped reference graphs of its own).
        /// </summary>
        /// <exception cref="EvolutionException">Bad settings or seeds.</exception>
        public static EvolutionSession InMemory(string name, EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, PreviewJudge judge,
            IReadOnlyList<GraphDocument>? grafts = null, NodeCatalog? catalog = null)
        {
            catalog ??= NodeCatalog.Default;
            grafts ??= Array.Empty<GraphDocument>();
            var store = new MemorySessionStore(name);
            var first = First(settings, seeds, catalog, judge, grafts);
            store.Commit(first, first.Population.Members);
            return new EvolutionSession(store, first, catalog, judge, grafts);
        }

        /// <summary>A new session's state: its settings checked, its locks resolved, its first population.</summary>
        private static SessionState First(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, NodeCatalog catalog,
            IOffspringFilter lookCheck, IReadOnlyList<GraphDocument> grafts)
        {
            var library = seeds.Select(s => s.Document).Concat(grafts).ToList();
            var scheme = BreedingSchemes.For(settings.Mode, catalog, lookCheck, () => library);
            EvolutionSettings.Require(scheme.Problems(settings), "bad settings");
            settings = settings.Clone();
            if (settings.Start == StartMode.Seeded) settings.Steady.Locks = ResolveLocks(settings.Steady.Locks, seeds.Select(s => s.Document));
            var random = new SessionRandom(settings.RngSeed);
            var (population, start) = scheme.Start(settings.Clone(), seeds, random);
            if (settings.Start == StartMode.Random) settings.Steady.Locks = ResolveLocks(settings.Steady.Locks, population.Members.Select(m => m.Document!));
            return new SessionState(settings, random, population, new List<UndoSnapshot>(), new List<StepOutcome> { start });
        }

        /// <summary>
        /// Opens the session in <paramref name="folder"/>, completing any action a crash interrupted;
        /// previews for the preview check use <paramref name="resources"/>.
        /// </summary>
        public static EvolutionSession Open(string folder, NodeCatalog? catalog = null, PreviewResources? resources = null) =>
            OpenWith(folder, catalog ?? NodeCatalog.Default, new PreviewJudge(resources));

        private static EvolutionSession OpenWith(string folder, NodeCatalog catalog, PreviewJudge judge)
        {
            var store = new SessionStore(folder);
            // Reading tidies the folder, so it is a writer too.
            using var writing = store.Lock();
            return new EvolutionSession(store, store.Read(), catalog, judge, Array.Empty<GraphDocument>());
        }

        /// <summary>
        /// Reads the session again when another writer (a <c>shaderevo</c> command, a script, another window)
        /// committed since this view read it; returns whether it did. Every action does this first; a view
        /// that shows the session (the window) calls it before each action to show what the action applies to.
        /// </summary>
        /// <exception cref="EvolutionException">The session is busy past the wait, or can no longer be read.</exception>
        public bool ReloadIfChanged()
        {
            using var writing = Store.Lock();
            return CatchUp();
        }

        /// <summary>The lock for one action, with the state brought up to the committed one.</summary>
        private IDisposable Writing()
        {
            var writing = Store.Lock();
            try
            {
                CatchUp();
                return writing;
            }
            catch
            {
                writing.Dispose();
                throw;
            }
        }

        private bool CatchUp()
        {
            if (Store.RevisionOnDisk() == state.Revision) return false;
            state = Store.Read();
            library = null;
            return true;
        }

        /// <summary>The member <paramref name="id"/>.</summary>
        /// <exception cref="EvolutionException">No such member (the message says if it was removed).</exception>
        public Individual Member(int id)
        {
            var member = state.Population.Member(id);
            if (member != null) return member;
            var record = state.Population.Record(id);
            string members = string.Join(", ", Members.Select(m => m.Id));
            throw new EvolutionException(record != null
                ? $"#{id} is no longer in the population (a later step removed it); members: {members}"
                : $"there is no individual #{id} in {Folder}; members: {members}");
        }

        /// <summary>The record of <paramref name="id"/>, member or removed.</summary>
        /// <exception cref="EvolutionException">The session never had it.</exception>
        public Individual Record(int id) => state.Population.Record(id)
            ?? throw new EvolutionException($"there is no individual #{id} in {Folder}; ids run from 1 to {state.Population.NextId - 1}");

        /// <summary>The graph file of member <paramref name="id"/>.</summary>
        public string FileOf(int id) => Store.LivingPath(Member(id).Id);

        /// <summary>Gives member <paramref name="id"/> a thumbs up or down, or clears its votes.</summary>
        public void Rate(int id, Vote vote)
        {
            using var writing = Writing();
            var member = Member(id);
            Commit(() => member.Rate(vote));
        }

        /// <summary>Changes the settings from now on (the window's settings panel).</summary>
        public void ChangeSettings(Action<EvolutionSettings> change)
        {
            using var writing = Writing();
            RequireNoRefine("change the settings");
            var changed = Changed(state.Settings, change);
            Commit(() => state.Settings = changed);
        }

        /// <summary>
        /// One step, as the session's scheme breeds it (<see cref="IBreedingScheme.Breed"/>). In the steady mode:
        /// parents <paramref name="parents"/> (two member ids) or by tournament, offspring by crossover and mutation
        /// replacing random non-elite members. In the baseline mode, one generation: the marked members are
        /// <paramref name="parents"/> (any number of member ids) or else those with a positive score (more ups
        /// than downs), and their children replace every member, saved elites included; none marked gives a
        /// fresh population. <paramref name="overrides"/> change the settings for this step only;
        /// <paramref name="lasting"/> changes them from this step on, committed with it (a step that fails changes neither).
        /// </summary>
        public StepOutcome Breed(IReadOnlyList<int>? parents = null, Action<EvolutionSettings>? overrides = null, Action<EvolutionSettings>? lasting = null)
        {
            RequireUsable();
            using var writing = Writing();
            RequireNoRefine("breed");
            var kept = lasting == null ? state.Settings : Changed(state.Settings, lasting);
            var settings = kept.Clone();
            overrides?.Invoke(settings);
            if (settings.Mode != state.Settings.Mode) throw ModeIsFixed();
            return TakeStep(kept, () => scheme.Breed(state.Population, settings, parents, state.Random));
        }

        /// <summary>
        /// "More like this" on member <paramref name="id"/> (<see cref="IMoreLikeThis.BreedLike"/>): every new tile of the step
        /// is a mutated copy of it, replacing as many members as the settings allow, never it nor a saved elite. An ordinary
        /// step (logged, undoable); <paramref name="overrides"/> and <paramref name="lasting"/> as for <see cref="Breed"/>.
        /// </summary>
        /// <exception cref="EvolutionException">The session's mode has no such step (the baseline), or the step cannot be bred.</exception>
        public StepOutcome BreedLike(int id, Action<EvolutionSettings>? overrides = null, Action<EvolutionSettings>? lasting = null)
        {
            RequireUsable();
            var like = scheme as IMoreLikeThis ?? throw new EvolutionException(
                $"\"more like this\" is a steady-state step; this session runs the {BreedingSchemes.Name(scheme.Mode)} mode, whose generations replace every member (mark one member and breed instead)");
            using var writing = Writing();
            Member(id);
            var kept = lasting == null ? state.Settings : Changed(state.Settings, lasting);
            var settings = kept.Clone();
            overrides?.Invoke(settings);
            if (settings.Mode != state.Settings.Mode) throw ModeIsFixed();
            return TakeStep(kept, () => like.BreedLike(state.Population, settings, id, state.Random));
        }

        /// <summary>
        /// Replaces member <paramref name="id"/>, whose shader Unity could not compile, by one new
        /// offspring in its place (<see cref="IBreedingScheme.ReplaceBroken"/>): of its own two parents when
        /// both are still members, else of a tournament's. It is an ordinary step (recorded, undoable); a
        /// saved elite is never replaced.
        /// </summary>
        public StepOutcome ReplaceBroken(int id)
        {
            RequireUsable();
            using var writing = Writing();
            RequireNoRefine("replace a member");
            Member(id);
            return TakeStep(state.Settings, () => scheme.ReplaceBroken(state.Population, state.Settings.Clone(), id, state.Random));
        }

        private StepOutcome TakeStep(EvolutionSettings kept, Func<StepOutcome> breed)
        {
            var population = state.Population;
            var snapshot = new UndoSnapshot(population.Step + 1, population.Members.Select(m => m.Id).ToList(),
                population.Members.ToDictionary(m => m.Id, m => (m.Ups, m.Downs)));
            StepOutcome outcome;
            try
            {
                outcome = breed();
                state.Settings = kept;
                state.Undo.Add(snapshot);
                state.Steps.Add(outcome);
                Store.Commit(state, outcome.Added.Select(id => population.Member(id)!));
            }
            catch
            {
                Recover();
                throw;
            }
            Tidy(() =>
            {
                foreach (var id in outcome.Removed) Store.Retire(id);
            });
            return outcome;
        }

        /// <summary>
        /// Undoes the last step not yet undone: the members, their order and votes are as they were
        /// before it, the offspring it made are gone (files included). A step whose offspring has been
        /// saved as an elite cannot be undone, as saved elites are never removed.
        /// </summary>
        public StepOutcome Undo()
        {
            RequireUsable();
            using var writing = Writing();
            if (state.Refine != null)
                throw new EvolutionException($"a refine of #{state.Refine.Member} is open: undo its last pick (shaderevo refine DIR --undo), or finish or cancel it first");
            if (state.Undo.Count == 0) throw new EvolutionException("nothing to undo: no step has been taken (or every step has been undone)");
            var snapshot = state.Undo[state.Undo.Count - 1];
            var population = state.Population;
            var offspring = population.Records.Where(r => r.Born == snapshot.Step && !snapshot.Members.Contains(r.Id)).Select(r => r.Id).ToList();
            var saved = offspring.Select(id => population.Record(id)!).Where(r => r.Saved).ToList();
            if (saved.Count > 0)
                throw new EvolutionException($"cannot undo step {snapshot.Step}: its offspring {string.Join(", ", saved)} {(saved.Count == 1 ? "is a saved elite" : "are saved elites")} ({string.Join(", ", saved.SelectMany(s => s.SavedTo))}), and saved elites are never removed");
            var current = population.Members.Select(m => m.Id).ToList();
            var restored = snapshot.Members.Where(id => !current.Contains(id)).ToList();
            try
            {
                foreach (var id in restored) Store.Restore(id);
                foreach (var id in restored) population.Record(id)!.Document = Store.LoadRecord(id);
                population.SetMembers(snapshot.Members);
                foreach (var member in population.Members) (member.Ups, member.Downs) = snapshot.Votes[member.Id];
                foreach (var id in offspring) population.Forget(id);
                population.Step = snapshot.Step - 1;
                state.Undo.RemoveAt(state.Undo.Count - 1);
                state.Steps.RemoveAll(s => s.Step == snapshot.Step);
                Store.WriteState(state);
            }
            catch
            {
                Recover();
                throw;
            }
            Tidy(() =>
            {
                foreach (var id in offspring) Store.Forget(id);
                foreach (var id in restored) Store.DropHistoryCopy(id);
            });
            return new StepOutcome(snapshot.Step, Array.Empty<int>(), false, restored, offspring);
        }

        /// <summary>
        /// Saves member <paramref name="id"/> as an ordinary <c>.shadergraph</c> in <paramref name="folder"/>
        /// (a project's Assets folder, typically) under a name no file has there, and, in the steady mode,
        /// protects it from removal. In the baseline mode the save is only the copy: the next generation
        /// replaces the member like any other (the original tool kept no elites). Returns the file written.
        /// </summary>
        public string SaveElite(int id, string folder)
        {
            using var writing = Writing();
            var member = Member(id);
            string target = Path.GetFullPath(folder);
            if (File.Exists(target)) throw new EvolutionException($"{target} is a file; give the folder to save into");
            try
            {
                string path = Store.SaveElite(id, target, member.Document!);
                Commit(() =>
                {
                    member.AddSavedTo(Relative(Folder, path));
                    member.AddSavedAt(Step);
                });
                return path;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new EvolutionException($"cannot save #{id} into {target}: {e.Message}", e);
            }
        }

        /// <summary>
        /// What the baseline grafts from: the session's seeds (the first population's individuals with no
        /// parents), read from the session's own files, so a session needs nothing outside its folder.
        /// Seeds never change, so they are read once per open session, not at every generation (after the
        /// first, the seeds are no longer members and would each be read again from the history folder).
        /// </summary>
        private IReadOnlyList<GraphDocument> Library() =>
            library ??= Records.Where(r => r.Born == 0 && r.Parents.Count == 0).Select(r => r.Document ?? Store.LoadRecord(r.Id)).Concat(grafts).ToList();

        private static EvolutionException ModeIsFixed() =>
            new EvolutionException("the mode (steady or baseline) is chosen when a session starts and cannot change; start a new session for the other");

        private void Commit(Action change)
        {
            RequireUsable();
            try
            {
                change();
                Store.WriteState(state);
            }
            catch
            {
                Recover();
                throw;
            }
        }

        /// <summary>After a failed action: the state on disk again, or, when even that cannot be read, no state (so nothing half-done is ever committed).</summary>
        private void Recover()
        {
            try
            {
                state = Store.Read();
            }
            catch (Exception e) when (e is EvolutionException || e is IOException || e is UnauthorizedAccessException)
            {
                broken = true;
            }
        }

        private void RequireUsable()
        {
            if (broken) throw new EvolutionException($"an action on the session in {Folder} failed and its state could not be read back; open the session again");
        }

        /// <summary>Tidying after a commit: the action has happened, so a failure here is left for the next <see cref="Open"/> to finish.</summary>
        private static void Tidy(Action tidy)
        {
            try
            {
                tidy();
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
            }
        }

        /// <summary>A copy of <paramref name="settings"/> with <paramref name="change"/> applied, checked, its locks spelled as the members' blocks.</summary>
        private EvolutionSettings Changed(EvolutionSettings settings, Action<EvolutionSettings> change)
        {
            var changed = settings.Clone();
            change(changed);
            if (changed.Mode != settings.Mode) throw ModeIsFixed();
            EvolutionSettings.Require(scheme.Problems(changed), "bad settings");
            changed.Steady.Locks = ResolveLocks(changed.Steady.Locks, Members.Select(m => m.Document!));
            return changed;
        }

        private static IReadOnlyList<string> ResolveLocks(IReadOnlyList<string> locks, IEnumerable<GraphDocument> graphs)
        {
            try
            {
                return BlockLocks.Resolve(locks, graphs);
            }
            catch (ArgumentException e)
            {
                throw new EvolutionException("bad lock: " + e.Message, e);
            }
        }

        /// <summary><paramref name="path"/> relative to <paramref name="folder"/>, with forward slashes: the same on every machine.</summary>
        private static string Relative(string folder, string path) =>
            Path.GetRelativePath(folder, Path.GetFullPath(path)).Replace('\\', '/');
    }
}
