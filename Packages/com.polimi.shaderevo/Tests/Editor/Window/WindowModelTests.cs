using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Window;

namespace Polimi.ShaderEvo.Core.Tests.Window
{
    /// <summary>The window's view-model over a real session from the sample seed.</summary>
    public class WindowModelTests
    {
        private static WindowModel Model(TempFolder temp, int population = 8)
        {
            var settings = new EvolutionSettings { PopulationSize = population, Steady = { LookCheck = false } };
            return new WindowModel(EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph }));
        }

        [Test]
        public void PagesShowThePopulationInOrder()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp, 8);
            model.PageSize = 3;
            Assert.That(model.PageCount, Is.EqualTo(3));
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            Assert.That(model.PageMembers.Select(m => m.Id), Is.EqualTo(ids.Take(3)));
            model.ShowPage(2);
            Assert.That(model.PageMembers.Select(m => m.Id), Is.EqualTo(ids.Skip(6)));
            model.ShowPage(9);
            Assert.That(model.Page, Is.EqualTo(2), "clamped to the last page");
            model.PageSize = 4;
            Assert.That(model.Page, Is.EqualTo(1), "the first tile of the page (#7) stays in view");
            Assert.That(() => model.PageSize = 0, Throws.TypeOf<System.ArgumentOutOfRangeException>());
        }

        [Test]
        public void MoreLikeThisOnATileBreedsFromItAloneInTheSteadyModeOnly()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            Assert.That(model.IsEnabled(WindowAction.MoreLikeThis), Is.True);
            int liked = model.Session.Members[2].Id;
            var outcome = model.MoreLikeThis(liked);
            Assert.That(outcome, Is.Not.Null, model.Message);
            Assert.That(outcome!.Added.Count, Is.EqualTo(6));
            Assert.That(outcome.Added.All(id => model.Session.Member(id).Parents.SequenceEqual(new[] { liked })), Is.True);
            Assert.That(outcome.Added.All(id => model.Tile(id).State == TileState.Queued), Is.True, "the new tiles queue for their previews");
            Assert.That(model.MoreLikeThis(999), Is.Null);
            Assert.That(model.Message, Does.Contain("#999"), "a failed action says why and changes nothing");

            var settings = new EvolutionSettings { Mode = SessionMode.Baseline, PopulationSize = 6, Strength = MutationStrength.High };
            var baseline = new WindowModel(EvolutionSession.Create(temp["baseline"], settings, new[] { Corpus.SeedGraph }));
            Assert.That(baseline.IsEnabled(WindowAction.MoreLikeThis), Is.False);
            Assert.That(baseline.MoreLikeThis(2), Is.Null);
            Assert.That(baseline.Message, Does.Contain("steady-state"));
        }

        [Test]
        public void BreedSelectedNeedsExactlyTwo()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            Assert.That(model.CanBreedSelected, Is.False);
            Assert.That(model.BreedSelected(), Is.Null);
            Assert.That(model.Message, Is.EqualTo("select exactly two individuals to breed them (0 selected)"));
            model.ToggleSelection(ids[1]);
            model.ToggleSelection(ids[4]);
            Assert.That(model.CanBreedSelected, Is.True);
            var outcome = model.BreedSelected()!;
            Assert.That(model.Message, Is.Null);
            Assert.That(outcome.Parents, Is.EqualTo(new[] { ids[1], ids[4] }));
            Assert.That(outcome.ChosenByUser, Is.True);
            foreach (var id in outcome.Added) Assert.That(model.Tile(id).State, Is.EqualTo(TileState.Queued), "offspring queue for their GPU previews");
            Assert.That(model.Selection, Is.EqualTo(new[] { ids[1], ids[4] }), "parents are never removed, so they stay selected");
            model.ToggleSelection(ids[1]);
            Assert.That(model.Selection, Is.EqualTo(new[] { ids[4] }));
            Assert.That(model.CanBreedSelected, Is.False);
        }

        [Test]
        public void InTheBaselineModeTheSelectedAreTheMarks()
        {
            using var temp = new TempFolder("window");
            var settings = new EvolutionSettings { Mode = SessionMode.Baseline, PopulationSize = 6, Strength = MutationStrength.High };
            var model = new WindowModel(EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph }));
            Assert.That(model.Session.Scheme.ParentChoice, Is.EqualTo(ParentChoice.AnyNumber));
            Assert.That(model.CanBreedSelected, Is.False);
            Assert.That(model.BreedSelected(), Is.Null);
            Assert.That(model.Message, Is.EqualTo("select the individuals to breed the next generation from"));
            model.ToggleSelection(4);
            Assert.That(model.CanBreedSelected, Is.True, "one mark is enough: its clones");
            var outcome = model.BreedSelected()!;
            Assert.That(outcome.Parents, Is.EqualTo(new[] { 4 }));
            Assert.That(model.Session.Members.All(m => m.Parents.SequenceEqual(new[] { 4 })), Is.True);
            Assert.That(model.Selection, Is.Empty, "the whole population is new");
            Assert.That(model.Session.Members.All(m => model.Tile(m.Id).State == TileState.Queued), Is.True, "every tile waits for its preview");
            model.Rate(model.Session.Members[0].Id, Vote.Up);
            model.Rate(model.Session.Members[5].Id, Vote.Up);
            var marked = new[] { model.Session.Members[0].Id, model.Session.Members[5].Id };
            Assert.That(model.BreedTournament()!.Parents, Is.EqualTo(marked), "\"Breed\" breeds from the thumbs up");
        }

        [Test]
        public void TournamentBreedingUndoAndTheirTiles()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            var before = model.Session.Members.Select(m => m.Id).ToList();
            Assert.That(model.CanUndo, Is.False);
            Assert.That(model.Undo(), Is.Null);
            Assert.That(model.Message, Does.Contain("nothing to undo"));
            var outcome = model.BreedTournament()!;
            foreach (var gone in outcome.Removed) model.ToggleSelection(gone);
            Assert.That(model.Selection, Is.Empty, "removed members cannot be selected");
            model.Ready(outcome.Added[0]);
            Assert.That(model.Tile(outcome.Added[0]).State, Is.EqualTo(TileState.Ready));
            Assert.That(model.CanUndo, Is.True);
            model.ToggleSelection(outcome.Added[0]);
            Assert.That(model.Undo(), Is.Not.Null);
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(before));
            Assert.That(model.Selection, Is.Empty, "an undone offspring leaves the selection");
            foreach (var removed in outcome.Removed) Assert.That(model.Tile(removed).State, Is.EqualTo(TileState.Queued), "restored members queue again");
        }

        [Test]
        public void TileStatesFollowUnityAndABrokenShaderIsReplaced()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            int broken = ids[2];
            Assert.That(model.Tile(broken).State, Is.EqualTo(TileState.Queued));
            model.Compiling(broken);
            Assert.That(model.Tile(broken).State, Is.EqualTo(TileState.Compiling));
            model.ToggleSelection(broken);
            int? replacement = model.Failed(broken, "Shader error in 'individual-0003': undeclared identifier at line 12");
            Assert.That(replacement, Is.Not.Null);
            Assert.That(model.Message, Is.EqualTo($"#{broken}'s shader has errors; #{replacement} took its place"));
            Assert.That(model.Tile(broken), Is.EqualTo((TileState.Replaced, "Shader error in 'individual-0003': undeclared identifier at line 12")));
            Assert.That(model.Tile(replacement!.Value).State, Is.EqualTo(TileState.Queued));
            var members = model.Session.Members.Select(m => m.Id).ToList();
            Assert.That(members.IndexOf(replacement.Value), Is.EqualTo(2), "the replacement takes the broken one's place in the grid");
            Assert.That(members, Does.Not.Contain(broken));
            Assert.That(model.Selection, Is.Empty, "the broken individual left the selection");
            Assert.That(model.Session.Steps.Last().ChosenByUser, Is.False, "a seed's variant has one parent: the replacement's come from a tournament");
            // An ordinary step: undo brings the broken one back, shown with its errors and not compiled
            // (and replaced) again, so the user can undo past it.
            Assert.That(model.Undo(), Is.Not.Null);
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(ids));
            Assert.That(model.Tile(broken), Is.EqualTo((TileState.Error, "Shader error in 'individual-0003': undeclared identifier at line 12")));
            foreach (var id in ids.Where(id => id != broken)) model.Ready(id);
            Assert.That(model.NextPreview(), Is.Null, "nothing left to compile");
            Assert.That(model.PreviewProgress, Is.EqualTo((8, 8)), "an error is settled");
            // And so after a domain reload.
            var state = new WindowState();
            model.Capture(state);
            var reloaded = new WindowModel(EvolutionSession.Open(model.Session.Folder));
            reloaded.Restore(WindowState.FromJson(state.ToJson(), "state"));
            Assert.That(reloaded.Tile(broken).State, Is.EqualTo(TileState.Error));
            Assert.That(reloaded.NextPreview(), Is.Not.EqualTo(broken));
        }

        [Test]
        public void AfterThreeFailedReplacementsInARowTheWindowStopsReplacing()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            int failing = model.Session.Members[4].Id;
            for (int n = 0; n < WindowModel.MaxReplacementsInARow; n++)
                failing = model.Failed(failing, "Shader Graph is not installed")!.Value;
            int steps = model.Session.Step;
            Assert.That(model.Failed(failing, "Shader Graph is not installed"), Is.Null);
            Assert.That(model.Message, Does.Contain("3 replacements in a row had errors"));
            Assert.That(model.Tile(failing).State, Is.EqualTo(TileState.Error));
            Assert.That(model.Session.Step, Is.EqualTo(steps), "no step was taken");
            // A shader that compiles shows the project can compile them: replacing resumes.
            model.Ready(model.Session.Members[0].Id);
            int other = model.Session.Members[1].Id;
            Assert.That(model.Failed(other, "undeclared identifier"), Is.Not.Null);
        }

        [Test]
        public void PreviewsThatUnityCannotMakeAtAllStopWithoutReplacing()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.PreviewsUnavailable("Assets/x.shadergraph imports as a DefaultAsset (is Shader Graph installed?)");
            Assert.That(model.Message, Is.EqualTo("GPU previews unavailable: Assets/x.shadergraph imports as a DefaultAsset (is Shader Graph installed?); the tiles show the instant preview"));
            Assert.That(model.NextPreview(), Is.Null);
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(ids));
        }

        [Test]
        public void ABrokenOffspringIsReplacedByAnotherChildOfItsParents()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.ToggleSelection(ids[0]);
            model.ToggleSelection(ids[3]);
            var step = model.BreedSelected()!;
            int broken = step.Added[0];
            int replacement = model.Failed(broken, "errors")!.Value;
            Assert.That(model.Session.Member(replacement).Parents.OrderBy(p => p), Is.EqualTo(new[] { ids[0], ids[3] }.OrderBy(p => p)));
            Assert.That(model.Session.Steps.Last().ChosenByUser, Is.True, "the parents are the broken one's own");
        }

        [Test]
        public void ASavedEliteWithErrorsIsMarkedButNeverReplaced()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            int elite = model.Session.Members[1].Id;
            model.ToggleSelection(elite);
            Assert.That(model.SaveSelected(temp["elites"]), Has.Count.EqualTo(1));
            var before = model.Session.Members.Select(m => m.Id).ToList();
            Assert.That(model.Failed(elite, "errors"), Is.Null);
            Assert.That(model.Message, Does.StartWith($"#{elite}'s shader has errors and could not be replaced: ").And.Contain("saved elites are never removed"));
            Assert.That(model.Tile(elite), Is.EqualTo((TileState.Error, "errors")));
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(before));
            Assert.That(model.Tooltip(elite), Does.Contain("shader errors: errors"));
            model.Ready(elite);
            Assert.That(model.Tile(elite), Is.EqualTo((TileState.Ready, (string?)null)), "a reimport that compiles clears the error");
        }

        [Test]
        public void RatingSavingAndTheSelectionsFiles()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            int id = model.Session.Members[3].Id;
            model.Rate(id, Vote.Up);
            model.Rate(id, Vote.Up);
            Assert.That(model.Session.Member(id).Score, Is.EqualTo(2));
            Assert.That(model.Tooltip(id), Does.StartWith($"#{id}, score 2, parents #1, born in step 0"));
            Assert.That(model.CanUseSelection, Is.False);
            Assert.That(model.SaveSelected(temp["elites"]), Is.Empty);
            Assert.That(model.Message, Is.EqualTo("select the individuals to save"));
            model.ToggleSelection(id);
            Assert.That(model.SelectedFiles(), Is.EqualTo(new[] { model.Session.FileOf(id) }));
            var saved = model.SaveSelected(temp["elites"]);
            Assert.That(saved, Has.Count.EqualTo(1));
            Assert.That(File.Exists(Path.Combine(model.Session.Folder, saved[0])) || File.Exists(saved[0]), Is.True);
            Assert.That(model.Session.Member(id).Saved, Is.True);
            model.Rate(999, Vote.Up);
            Assert.That(model.Message, Does.Contain("#999"));
            Assert.That(model.Lineage(id), Does.StartWith($"#{id}"));
        }
    

        [Test]
        public void PreviewsAreMadePageFirstAndReportTheirProgress()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp, 8);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.PageSize = 3;
            model.ShowPage(1);
            Assert.That(model.NextPreview(), Is.EqualTo(ids[3]), "the page in view first");
            Assert.That(model.ProgressText, Is.EqualTo("GPU previews: 0 of 8 ready"));
            model.Compiling(ids[3]);
            Assert.That(model.NextPreview(), Is.EqualTo(ids[4]), "one compiling is not asked for again");
            Assert.That(model.PreviewProgress, Is.EqualTo((0, 8)), "compiling is not done");
            model.Ready(ids[3]);
            model.Ready(ids[4]);
            model.Ready(ids[5]);
            Assert.That(model.NextPreview(), Is.EqualTo(ids[0]), "then the other pages in order");
            Assert.That(model.PreviewProgress, Is.EqualTo((3, 8)));
            foreach (var id in ids) model.Ready(id);
            Assert.That(model.NextPreview(), Is.Null);
            Assert.That(model.ProgressText, Is.EqualTo("GPU previews: 8 of 8 ready"));
        }

        [Test]
        public void CancelledPreviewsWaitForTheNextStep()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp, 8);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.Ready(ids[0]);
            model.Compiling(ids[1]);
            model.CancelPreviews();
            Assert.That(model.PreviewsCancelled, Is.True);
            Assert.That(model.NextPreview(), Is.Null);
            Assert.That(model.Tile(ids[1]).State, Is.EqualTo(TileState.Queued), "a compile in flight is given up");
            Assert.That(model.Tile(ids[0]).State, Is.EqualTo(TileState.Ready), "finished previews stay");
            Assert.That(model.Message, Is.EqualTo("GPU previews cancelled: 7 tiles show the instant preview until the next step"));
            var step = model.BreedTournament()!;
            Assert.That(model.PreviewsCancelled, Is.False, "a step asks for previews again");
            Assert.That(model.NextPreview(), Is.Not.Null);
            Assert.That(step.Added.All(id => model.Tile(id).State == TileState.Queued), Is.True);
        }

        [Test]
        public void StrengthAndLocksChangeBetweenStepsAndBadOnesAreMessages()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp, 8);
            model.ChangeSettings(s => s.Strength = MutationStrength.High);
            Assert.That(model.Message, Is.Null);
            Assert.That(model.Session.Settings.Strength, Is.EqualTo(MutationStrength.High));
            model.ChangeSettings(s => s.Steady.Locks = new[] { "NoSuchBlock" });
            Assert.That(model.Message, Does.Contain("NoSuchBlock"));
            Assert.That(model.Session.Settings.Steady.Locks, Is.Empty, "a refused change changes nothing");
            model.ChangeSettings(s => s.Steady.OffspringPerStep = 0);
            Assert.That(model.Message, Does.StartWith("bad settings: offspring per step must be at least 1"));
        }

        [Test]
        public void ASessionChangedOnDiskIsReloadedBeforeTheNextAction()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            string folder = model.Session.Folder;
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            // The CLI (or a script) on the session the window has open.
            var outside = EvolutionSession.Open(folder);

            outside.Rate(ids[3], Vote.Up);
            model.Rate(ids[4], Vote.Up);
            Assert.That(model.Message, Is.Null);
            Assert.That(model.Session.Member(ids[3]).Ups, Is.EqualTo(1), "the window read the outside vote before its own");
            var votes = EvolutionSession.Open(folder);
            Assert.That((votes.Member(ids[3]).Ups, votes.Member(ids[4]).Ups), Is.EqualTo((1, 1)), "neither vote is lost");

            foreach (var id in ids) model.ToggleSelection(id);
            var bred = outside.Breed();
            Assert.That(model.Reload(), Is.True);
            Assert.That(model.Session.Step, Is.EqualTo(1));
            Assert.That(model.Selection, Is.EqualTo(ids.Where(id => !bred.Removed.Contains(id))), "members removed outside leave the selection");
            foreach (var id in bred.Added) Assert.That(model.Tile(id).State, Is.EqualTo(TileState.Queued), "offspring bred outside queue for their previews");
            Assert.That(model.Reload(), Is.False, "nothing changed since");

            outside.Breed();
            var step = model.BreedTournament()!;
            Assert.That(step.Step, Is.EqualTo(3), "the window's step follows the outside one");
            Assert.That(EvolutionSession.Open(folder).Steps.Select(s => s.Step), Is.EqualTo(new[] { 0, 1, 2, 3 }));

            outside.Undo();
            var undone = model.Undo()!;
            Assert.That(model.Message, Is.Null);
            Assert.That(undone.Step, Is.EqualTo(2), "the window undid the step before the one undone outside");
            Assert.That(model.Session.Members.Select(m => m.Id), Is.EqualTo(EvolutionSession.Open(folder).Members.Select(m => m.Id)));
            Assert.That(EvolutionSession.Open(folder).Step, Is.EqualTo(1));
        }

        [Test]
        public void TheScreeningLabelSaysWhetherTheModelScreensAndHowWell()
        {
            using var temp = new TempFolder("window");
            var model = Model(temp);
            Assert.That(model.ScreeningText, Does.StartWith("screening 4 candidates per offspring: too few votes yet (0 preferences"), "on by default");
            model.ChangeSettings(s => s.Steady.Screen = null);
            Assert.That(model.ScreeningText, Is.EqualTo("screening off"));
            model.ChangeSettings(s => s.Steady.Screen = 4);
            Assert.That(model.ScreeningText, Does.StartWith("screening 4 candidates per offspring: too few votes yet (0 preferences"));
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.Rate(ids[0], Vote.Up);
            Assert.That(model.ScreeningText, Does.Contain("(7 preferences"), "a thumbs up over the seven others, counted after the action");
        }
}
}
