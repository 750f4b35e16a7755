#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Refine;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// The refine actions (<see cref="RefineState"/>): a gallery over one member's constants. Starting, each pick, an undone
    /// pick and a cancel are committed like votes (the refine is in the session file, so a reopen shows the same strip);
    /// finishing is a step (undoable as any other) whose one offspring is the last picked variant, a child of the tile, in
    /// the tile's place. While a refine is open the population does not breed, so its tile stays.
    /// </summary>
    public sealed partial class EvolutionSession
    {
        /// <summary>The refine open, or null.</summary>
        public RefineState? Refining => state.Refine;

        /// <summary>The constants of the member refined, as the open refine's box (its locks are the settings').</summary>
        /// <exception cref="EvolutionException">No refine is open.</exception>
        public ConstantBox RefineBox() => BoxOf(RequireRefine());

        /// <summary>The variants of the strip shown, variant 1 first (copies of the tile with only constants changed).</summary>
        /// <exception cref="EvolutionException">No refine is open.</exception>
        public IReadOnlyList<GraphDocument> RefineStrip()
        {
            var refine = RequireRefine();
            var box = BoxOf(refine);
            return refine.Current.Points.Select(box.At).ToList();
        }

        /// <summary>The graph file of variant <paramref name="variant"/> (from 1) of the strip shown (written by every refine action).</summary>
        public string StripFileOf(int variant) => Store.StripPath(variant);

        /// <summary>
        /// Opens a refine of member <paramref name="id"/>: its unlocked constants become a box and the first strip of
        /// <paramref name="stripSize"/> variants runs from the tile (variant 1) along a random line. The refine's seed is drawn
        /// from the session's generator. Steady mode only (a baseline member's constants are redrawn every generation).
        /// </summary>
        /// <exception cref="EvolutionException">A refine is open, the mode is the baseline, no such member, or it has no constant to move.</exception>
        public RefineState StartRefine(int id, int stripSize = SequentialLineSearch.DefaultStripSize)
        {
            RequireUsable();
            using var writing = Writing();
            RequireNoRefine("refine another tile");
            if (scheme.Mode != SessionMode.Steady) throw new EvolutionException("refine is the steady mode's: the baseline redraws its constants every generation");
            if (stripSize < 2 || stripSize > 9) throw new EvolutionException($"a refine strip shows 2 to 9 variants (asked for {stripSize})");
            var member = Member(id);
            var box = ConstantBox.Of(member.Document!, new BlockLocks(state.Settings.Steady.Locks));
            if (box.Dimensions == 0) throw new EvolutionException($"#{id} has no constant refine could move (none outside the locked blocks)");
            Commit(() => state.Refine = RefineState.Start(id, box.Origin, stripSize, state.Random.Next()));
            ShowStrip();
            return state.Refine!;
        }

        /// <summary>Picks variant <paramref name="variant"/> (from 1) of the strip shown as the best: the model is refitted and the next strip shown.</summary>
        /// <exception cref="EvolutionException">No refine is open, or no such variant.</exception>
        public RefineState PickVariant(int variant)
        {
            RequireUsable();
            using var writing = Writing();
            var refine = RequireRefine();
            if (variant < 1 || variant > refine.StripSize) throw new EvolutionException($"variant {variant} is not one of the strip's 1 to {refine.StripSize}");
            var next = refine.Pick(variant);
            Commit(() => state.Refine = next);
            ShowStrip();
            return next;
        }

        /// <summary>Takes back the last pick, showing its strip again; with no pick, closes the refine as a cancel does. Returns the refine then open.</summary>
        /// <exception cref="EvolutionException">No refine is open.</exception>
        public RefineState? UndoPick()
        {
            RequireUsable();
            using var writing = Writing();
            var previous = RequireRefine().Unpick();
            Commit(() => state.Refine = previous);
            ShowStrip();
            return previous;
        }

        /// <summary>Closes the refine without changing the population.</summary>
        /// <exception cref="EvolutionException">No refine is open.</exception>
        public void CancelRefine()
        {
            RequireUsable();
            using var writing = Writing();
            RequireRefine();
            Commit(() => state.Refine = null);
            ShowStrip();
        }

        /// <summary>
        /// Closes the refine, keeping its last picked variant as a new member: a child of the tile made by this step, in
        /// the tile's place (the refined look supersedes it, and a near copy beside it would waste a tile); when the tile is a
        /// saved elite it stays, and the variant replaces a random member that is neither saved nor the tile.
        /// </summary>
        /// <exception cref="EvolutionException">No refine is open, nothing but the tile was picked, or the variant copies a member.</exception>
        public StepOutcome FinishRefine()
        {
            RequireUsable();
            StepOutcome outcome;
            using (Writing())
            {
                var refine = RequireRefine();
                var box = BoxOf(refine);
                var picked = refine.LastPicked ?? throw new EvolutionException("pick a variant before finishing the refine (or cancel it)");
                if (picked.SequenceEqual(box.Origin)) throw new EvolutionException($"the last pick is #{refine.Member} itself, so there is nothing to keep: pick another variant, or cancel the refine");
                var tile = Member(refine.Member);
                var graph = box.At(picked);
                outcome = TakeStep(state.Settings, () =>
                {
                    var population = state.Population;
                    var child = new Individual(population.TakeId(), graph, new[] { tile.Id },
                        new[] { $"refine of {tile}: {refine.Picks} pick{(refine.Picks == 1 ? "" : "s")}" }.Concat(box.Changes(box.Origin, picked)).ToList(), population.Step + 1);
                    if (population.Members.FirstOrDefault(m => m.Fingerprint == child.Fingerprint) is Individual copy)
                        throw new EvolutionException($"the refined variant computes what {copy} does; pick another variant, or cancel the refine");
                    var leaving = tile.Saved ? new RandomReplacement().ChooseRemoved(population.Members, new HashSet<int> { tile.Id }, 1, state.Random)[0] : tile;
                    population.Replace(leaving, child);
                    // As a step's removed members: a record's graph is read back when an undo needs it.
                    leaving.Document = null;
                    population.Step++;
                    state.Refine = null;
                    return new StepOutcome(population.Step, new[] { tile.Id }, true, new[] { child.Id }, new[] { leaving.Id });
                });
            }
            ShowStrip();
            return outcome;
        }

        /// <summary>Writes the strip shown (or removes it when no refine is open) again: after a crash between a refine's commit and its strip.</summary>
        public void ShowStrip()
        {
            var strip = state.Refine == null ? Array.Empty<GraphDocument>() : RefineStrip();
            Tidy(() => Store.WriteStrip(strip));
        }

        private RefineState RequireRefine() => state.Refine ?? throw new EvolutionException("no refine is open (start one on a member: shaderevo refine DIR ID)");

        private void RequireNoRefine(string action)
        {
            if (state.Refine != null)
                throw new EvolutionException($"cannot {action} while the refine of #{state.Refine.Member} is open: finish it (keeping the picked variant) or cancel it first");
        }

        /// <summary>The box of the refine's tile; a refine whose points are not of it (a hand-edited file) is a located error.</summary>
        private ConstantBox BoxOf(RefineState refine)
        {
            var box = ConstantBox.Of(Member(refine.Member).Document!, new BlockLocks(state.Settings.Steady.Locks));
            int coordinates = refine.Current.Points[0].Length;
            if (coordinates != box.Dimensions)
                throw new EvolutionException($"{System.IO.Path.Combine(Folder, "population.json")}: refine.rounds: the strips' points have {coordinates} coordinates, but #{refine.Member} has {box.Dimensions} constants to refine; cancel the refine");
            return box;
        }
    }
}
