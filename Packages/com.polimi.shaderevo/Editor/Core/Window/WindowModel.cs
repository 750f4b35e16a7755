#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Preference;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Refine;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Core.Window
{
    /// <summary>
    /// What the Shader Evolution window shows and does, without Unity: the paged grid, the selection,
    /// which actions are enabled, what each click does to the session, and each tile's preview state.
    /// The window binds its UI elements to this and reports Unity's import and compile events back;
    /// every action either succeeds or leaves a readable <see cref="Message"/> and the session as it was.
    /// </summary>
    public sealed class WindowModel
    {
        private readonly List<int> selection = new List<int>();
        private readonly Dictionary<int, (TileState State, string? Error)> tiles = new Dictionary<int, (TileState, string?)>();
        // Members whose shaders had errors, with the errors: an undo that brings one back shows it marked
        // instead of compiling it again (and replacing it again, which would undo the undo).
        private readonly SortedDictionary<int, string> broken = new SortedDictionary<int, string>();
        private int replacementsInARow;

        /// <summary>
        /// How many shaders in a row may fail and be replaced automatically before the window stops replacing:
        /// when every replacement fails too, the project lacks something (Shader Graph, the graphs' pipeline),
        /// and more replacements would only grow the session.
        /// </summary>
        public const int MaxReplacementsInARow = 3;
        private int pageSize = 12;
        private int page;

        /// <summary>A view of <paramref name="session"/>: every member starts queued for its GPU preview.</summary>
        public WindowModel(EvolutionSession session)
        {
            Session = session ?? throw new ArgumentNullException(nameof(session));
            foreach (var member in session.Members) tiles[member.Id] = (TileState.Queued, null);
        }

        /// <summary>The session shown.</summary>
        public EvolutionSession Session { get; }

        /// <summary>What the last action could not do (for the window's status line), or null.</summary>
        public string? Message { get; private set; }

        private ScreeningStatus? screening;

        /// <summary>Tiles per page (at least 1); changing it keeps the first tile of the page in view.</summary>
        public int PageSize
        {
            get => pageSize;
            set
            {
                if (value < 1) throw new ArgumentOutOfRangeException(nameof(value), "a page shows at least one tile");
                int first = page * pageSize;
                pageSize = value;
                page = Math.Min(first / pageSize, PageCount - 1);
            }
        }

        /// <summary>The page shown, from 0.</summary>
        public int Page => page;

        /// <summary>How many pages the population fills (at least 1).</summary>
        public int PageCount => Math.Max(1, (Session.Members.Count + pageSize - 1) / pageSize);

        /// <summary>The members on the page shown, in the population's order.</summary>
        public IReadOnlyList<Individual> PageMembers => Session.Members.Skip(page * pageSize).Take(pageSize).ToList();

        /// <summary>Shows page <paramref name="index"/> (clamped to the pages there are).</summary>
        public void ShowPage(int index) => page = Math.Max(0, Math.Min(index, PageCount - 1));

        /// <summary>The selected members, in the order they were selected.</summary>
        public IReadOnlyList<int> Selection => selection;

        /// <summary>Selects <paramref name="id"/> or, when selected, deselects it.</summary>
        public void ToggleSelection(int id)
        {
            if (!selection.Remove(id) && Session.Members.Any(m => m.Id == id)) selection.Add(id);
        }

        /// <summary>What the window remembers of this view (into <paramref name="state"/>: page, page size, selection).</summary>
        public void Capture(WindowState state)
        {
            state.SessionFolder = Session.Folder;
            state.PageSize = pageSize;
            state.Page = page;
            state.Selection = selection.ToList();
            state.Broken = new SortedDictionary<int, string>(broken);
        }

        /// <summary>Takes back the page, page size, selection and known shader errors of <paramref name="state"/> (members gone since are dropped).</summary>
        public void Restore(WindowState state)
        {
            broken.Clear();
            foreach (var pair in state.Broken)
                if (Session.Records.Any(r => r.Id == pair.Key)) broken[pair.Key] = pair.Value;
            foreach (var member in Session.Members)
                if (broken.TryGetValue(member.Id, out var errors)) tiles[member.Id] = (TileState.Error, errors);
            pageSize = Math.Max(1, state.PageSize);
            page = Math.Max(0, Math.Min(state.Page, PageCount - 1));
            selection.Clear();
            foreach (var id in state.Selection)
                if (!selection.Contains(id) && Session.Members.Any(m => m.Id == id)) selection.Add(id);
        }

        /// <summary>The preview state of member <paramref name="id"/>, and its shader's errors when it has some.</summary>
        public (TileState State, string? Error) Tile(int id) => tiles.TryGetValue(id, out var tile) ? tile : (TileState.Queued, null);

        /// <summary>
        /// Whether "Breed selected" is enabled: as many members selected as the session's scheme takes as parents
        /// (<see cref="IBreedingScheme.ParentChoice"/>: exactly two; in the baseline mode, the marks, at least one).
        /// </summary>
        public bool CanBreedSelected => !IsRefining && (Session.Scheme.ParentChoice == ParentChoice.AnyNumber ? selection.Count > 0 : selection.Count == 2);

        /// <summary>Whether "Breed" (tournament) is enabled: a population to choose from, and no refine open.</summary>
        public bool CanBreed => !IsRefining && Session.Members.Count >= 2;

        /// <summary>
        /// Whether a tile's "More like this" is enabled: the session's scheme has the step (<see cref="IMoreLikeThis"/>: the
        /// steady state, not the baseline) another member could leave for its offspring, and no refine is open.
        /// </summary>
        public bool CanMoreLikeThis => !IsRefining && Session.Scheme is IMoreLikeThis && Session.Members.Count(m => !m.Saved) >= 2;

        /// <summary>Whether "Undo" is enabled: a step to undo, or, while a refine is open, its last pick (or its start).</summary>
        public bool CanUndo => IsRefining || Session.CanUndo;

        /// <summary>Whether a refine is open: the window shows its strip above the grid, and the population does not breed meanwhile.</summary>
        public bool IsRefining => Session.Refining != null;

        /// <summary>Whether a tile's "Refine" button is enabled: the steady mode, and no refine open.</summary>
        public bool CanRefine => !IsRefining && Session.Scheme.Mode == SessionMode.Steady;

        /// <summary>Whether "Save selected as elite", "Open in Shader Graph" and "Show in Project" are enabled: something selected.</summary>
        public bool CanUseSelection => selection.Count > 0;

        /// <summary>Whether <paramref name="action"/>'s button is enabled.</summary>
        public bool IsEnabled(WindowAction action) => action switch
        {
            WindowAction.BreedSelected => CanBreedSelected,
            WindowAction.Breed => CanBreed,
            WindowAction.MoreLikeThis => CanMoreLikeThis,
            WindowAction.Undo => CanUndo,
            WindowAction.SaveSelected => CanUseSelection,
            WindowAction.OpenInShaderGraph => CanUseSelection,
            WindowAction.ShowInProject => CanUseSelection,
            WindowAction.CancelPreviews => !PreviewsCancelled && PreviewProgress.Done < PreviewProgress.Total,
            WindowAction.FinishRefine => Session.Refining?.Picks > 0,
            WindowAction.CancelRefine => IsRefining,
            _ => false,
        };

        /// <summary>A thumbs up or down (or clear) on member <paramref name="id"/>.</summary>
        public void Rate(int id, Vote vote) => Act(() => Session.Rate(id, vote));

        /// <summary>
        /// "Breed selected": the two selected members are the parents (in the baseline mode, the selected
        /// members are the marks of the next generation). Returns the step, or null with a <see cref="Message"/>.
        /// </summary>
        public StepOutcome? BreedSelected()
        {
            if (!CanBreedSelected)
            {
                Message = Session.Scheme.ParentChoice == ParentChoice.AnyNumber ? "select the individuals to breed the next generation from"
                    : $"select exactly two individuals to breed them ({selection.Count} selected)";
                return null;
            }
            return Breed(selection.ToList());
        }

        /// <summary>
        /// "Breed": tournament selection on the scores (in the baseline mode, the next generation from the
        /// members with a thumbs up). Returns the step, or null with a <see cref="Message"/>.
        /// </summary>
        public StepOutcome? BreedTournament() => Breed(null);

        /// <summary>
        /// "More like this" on member <paramref name="id"/>'s tile (<see cref="EvolutionSession.BreedLike"/>): every offspring of
        /// the step is a mutated copy of it. Returns the step, or null with a <see cref="Message"/>.
        /// </summary>
        public StepOutcome? MoreLikeThis(int id)
        {
            if (Session.Scheme is not IMoreLikeThis)
            {
                Message = "\"more like this\" is a steady-state step; in the baseline mode select the tile and breed from it";
                return null;
            }
            StepOutcome? outcome = null;
            Act(() =>
            {
                outcome = Session.BreedLike(id);
                Refresh();
            });
            return outcome;
        }

        /// <summary>
        /// "Undo": the last step back; while a refine is open, its last pick (with none, the refine closes). Returns the step
        /// undone, or null (for a pick, or with a <see cref="Message"/>).
        /// </summary>
        public StepOutcome? Undo()
        {
            StepOutcome? undone = null;
            Act(() =>
            {
                if (Session.Refining != null) Session.UndoPick();
                else undone = Session.Undo();
                Refresh();
            });
            return undone;
        }

        /// <summary>A tile's "Refine": opens a refine of member <paramref name="id"/>'s constants. Returns it, or null with a <see cref="Message"/>.</summary>
        public RefineState? Refine(int id)
        {
            RefineState? opened = null;
            Act(() => opened = Session.StartRefine(id));
            return opened;
        }

        /// <summary>A strip variant's "Pick": variant <paramref name="variant"/> (from 1) is the best; the next strip is shown. Null with a <see cref="Message"/> when it cannot.</summary>
        public RefineState? PickVariant(int variant)
        {
            RefineState? next = null;
            Act(() => next = Session.PickVariant(variant));
            return next;
        }

        /// <summary>"Keep refined": the last picked variant takes the tile's place. Returns the step, or null with a <see cref="Message"/>.</summary>
        public StepOutcome? FinishRefine()
        {
            StepOutcome? outcome = null;
            Act(() =>
            {
                outcome = Session.FinishRefine();
                Refresh();
            });
            return outcome;
        }

        /// <summary>"Cancel refine": the refine closes, the population as it was.</summary>
        public void CancelRefine() => Act(() => Session.CancelRefine());

        /// <summary>The variants of the strip shown (variant 1 first), none when no refine is open.</summary>
        public IReadOnlyList<GraphDocument> StripVariants() => IsRefining ? Session.RefineStrip() : Array.Empty<GraphDocument>();

        /// <summary>The strip's heading, e.g. "Refine #3: round 2, 1 pick, 26 constants. Pick the best variant."; empty when no refine is open.</summary>
        public string StripText
        {
            get
            {
                var refine = Session.Refining;
                if (refine == null) return "";
                return $"Refine #{refine.Member}: round {refine.Rounds.Count}, {refine.Picks} pick{(refine.Picks == 1 ? "" : "s")}, {Session.RefineBox().Dimensions} constants. " +
                    (refine.Picks == 0 ? "Variant 1 is the tile; pick the best variant." : "Variant 1 is the best so far; pick the best variant, or keep the last pick.");
            }
        }

        /// <summary>"Save selected as elite": each selected member into <paramref name="folder"/>; the paths written (those saved before an error).</summary>
        public IReadOnlyList<string> SaveSelected(string folder)
        {
            var saved = new List<string>();
            if (!CanUseSelection)
            {
                Message = "select the individuals to save";
                return saved;
            }
            Act(() =>
            {
                foreach (var id in selection) saved.Add(Session.SaveElite(id, folder));
            });
            return saved;
        }

        /// <summary>The graph file of each selected member (for "Open in Shader Graph" and "Show in Project").</summary>
        public IReadOnlyList<string> SelectedFiles() => selection.Select(Session.FileOf).ToList();

        /// <summary>
        /// The next member whose GPU preview Unity should make: a queued tile of the page shown first,
        /// then the other pages in order; null when none waits or the user cancelled the previews.
        /// </summary>
        public int? NextPreview()
        {
            if (PreviewsCancelled) return null;
            foreach (var member in PageMembers.Concat(Session.Members))
                if (Tile(member.Id).State == TileState.Queued) return member.Id;
            return null;
        }

        /// <summary>How many members have their GPU preview settled (ready, error or replaced), of how many.</summary>
        public (int Done, int Total) PreviewProgress
        {
            get
            {
                int done = Session.Members.Count(m => Tile(m.Id).State != TileState.Queued && Tile(m.Id).State != TileState.Compiling);
                return (done, Session.Members.Count);
            }
        }

        /// <summary>What the window's progress report says while previews are made, e.g. "GPU previews: 3 of 8 ready".</summary>
        public string ProgressText
        {
            get
            {
                var (done, total) = PreviewProgress;
                return $"GPU previews: {done} of {total} ready";
            }
        }

        /// <summary>
        /// Whether the session pre-screens offspring and how confident its preference model is, for the window's
        /// screening label: <c>screening off</c>, or e.g. <c>screening 4 candidates per offspring: accuracy 0.72 on the
        /// latest 18 preferences</c>. Worked out once per action (it fits the model), not at every repaint.
        /// </summary>
        public string ScreeningText => (screening ??= Session.Screening).ToString();

        /// <summary>Whether the user cancelled the GPU previews (the tiles keep their instant pictures until the next step).</summary>
        public bool PreviewsCancelled { get; private set; }

        /// <summary>Cancels the GPU previews still queued or compiling: their tiles go back to waiting and keep the instant picture.</summary>
        public void CancelPreviews()
        {
            PreviewsCancelled = true;
            foreach (var id in tiles.Keys.Where(id => tiles[id].State == TileState.Compiling).ToList()) tiles[id] = (TileState.Queued, null);
            int waiting = tiles.Values.Count(t => t.State == TileState.Queued);
            Message = $"GPU previews cancelled: {waiting} tiles show the instant preview until the next step";
        }

        /// <summary>Changes the settings from the next step on (strength, locks, …); bad settings leave a <see cref="Message"/>.</summary>
        public void ChangeSettings(Action<EvolutionSettings> change) => Act(() => Session.ChangeSettings(change));

        /// <summary>Unity started importing or compiling member <paramref name="id"/>'s shader.</summary>
        public void Compiling(int id) => SetTile(id, TileState.Compiling, null);

        /// <summary>Member <paramref name="id"/>'s shader compiled without errors (so the project can compile these shaders).</summary>
        public void Ready(int id)
        {
            SetTile(id, TileState.Ready, null);
            broken.Remove(id);
            replacementsInARow = 0;
        }

        /// <summary>
        /// Unity cannot preview this session's shaders at all (<paramref name="reason"/>: Shader Graph missing,
        /// a pipeline the graphs need...): the GPU previews stop as if cancelled, nothing is replaced, and the
        /// reason is the <see cref="Message"/>.
        /// </summary>
        public void PreviewsUnavailable(string reason)
        {
            CancelPreviews();
            Message = $"GPU previews unavailable: {reason}; the tiles show the instant preview";
        }

        /// <summary>
        /// Member <paramref name="id"/>'s shader has errors (<paramref name="errors"/>, as Unity reports them):
        /// its tile is marked, and a new offspring is bred into its place (<see cref="EvolutionSession.ReplaceBroken"/>).
        /// Returns the replacement's id, or null when there is none (a saved elite, or breeding failed: see <see cref="Message"/>).
        /// </summary>
        public int? Failed(int id, string errors)
        {
            if (!tiles.ContainsKey(id)) return null;
            tiles[id] = (TileState.Error, errors);
            broken[id] = errors;
            if (replacementsInARow >= MaxReplacementsInARow)
            {
                Message = $"#{id}'s shader has errors too and is not replaced: {MaxReplacementsInARow} replacements in a row had errors, so the project may lack what these shaders need (Shader Graph, their render pipeline)";
                return null;
            }
            StepOutcome? outcome = null;
            Act(() =>
            {
                outcome = Session.ReplaceBroken(id);
                Refresh();
            });
            if (outcome == null)
            {
                Message = $"#{id}'s shader has errors and could not be replaced: {Message}";
                return null;
            }
            replacementsInARow++;
            int replacement = outcome.Added[0];
            tiles[id] = (TileState.Replaced, errors);
            Message = $"#{id}'s shader has errors; #{replacement} took its place";
            return replacement;
        }

        /// <summary>The tooltip of member <paramref name="id"/>: its parents, its step, and the operations that made it.</summary>
        public string Tooltip(int id)
        {
            var member = Session.Record(id);
            string parents = member.Parents.Count == 0 ? "no parents" : "parents " + string.Join(", ", member.Parents.Select(p => "#" + p));
            var lines = new List<string> { $"#{member.Id}, score {member.Score}, {parents}, born in step {member.Born}" };
            lines.AddRange(member.Operations);
            if (Tile(id).Error is string error) lines.Add("shader errors: " + error);
            return string.Join("\n", lines);
        }

        /// <summary>The lineage of member <paramref name="id"/>, as the lineage view shows it.</summary>
        public string Lineage(int id) => LineageTree.Render(Session.Records, Session.Members.Select(m => m.Id).ToList(), id);

        private StepOutcome? Breed(IReadOnlyList<int>? parents)
        {
            StepOutcome? outcome = null;
            Act(() =>
            {
                outcome = Session.Breed(parents);
                Refresh();
            });
            return outcome;
        }

        /// <summary>After a step or an undo: new members queue for their previews (cancelled previews resume), gone ones leave the tiles and the selection.</summary>
        private void Refresh()
        {
            PreviewsCancelled = false;
            var members = new HashSet<int>(Session.Members.Select(m => m.Id));
            // Replaced tiles stay known (the window names what replaced them) until their id comes back by an undo.
            foreach (var id in tiles.Keys.Where(id => !members.Contains(id) && tiles[id].State != TileState.Replaced).ToList()) tiles.Remove(id);
            // A broken member an undo brought back shows its errors; it is not compiled (and replaced) again.
            foreach (var id in members.Where(id => tiles.TryGetValue(id, out var tile) && tile.State == TileState.Replaced).ToList())
                tiles[id] = broken.TryGetValue(id, out var errors) ? (TileState.Error, errors) : (TileState.Queued, null);
            foreach (var id in members)
                if (!tiles.ContainsKey(id)) tiles[id] = (TileState.Queued, null);
            selection.RemoveAll(id => !members.Contains(id));
            page = Math.Min(page, PageCount - 1);
        }

        private void SetTile(int id, TileState state, string? error)
        {
            if (tiles.ContainsKey(id)) tiles[id] = (state, error);
        }

        /// <summary>
        /// Shows the session as it is on disk when something outside the window (a <c>shaderevo</c> command,
        /// a script) changed it since: tiles and selection follow the new members. Returns whether it changed.
        /// Every action calls it first, so the action applies to the session as it now is.
        /// </summary>
        public bool Reload()
        {
            if (!Session.ReloadIfChanged()) return false;
            screening = null;
            Refresh();
            return true;
        }

        /// <summary>Runs an action on the session as it is on disk; an expected failure becomes the <see cref="Message"/> (the session keeps its state).</summary>
        private void Act(Action action)
        {
            try
            {
                Reload();
                action();
                Message = null;
            }
            catch (EvolutionException e)
            {
                Message = e.Message;
            }
            catch (Exception e) when (e is System.IO.IOException || e is UnauthorizedAccessException)
            {
                // The disk refused (a file locked by another program, a full disk): the session on disk is as it was.
                Message = "the session's files could not be written or read: " + e.Message;
            }
            screening = null;
        }
    }
}
