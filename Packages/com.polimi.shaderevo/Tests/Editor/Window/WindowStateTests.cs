using System;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Window;

namespace Polimi.ShaderEvo.Core.Tests.Window
{
    /// <summary>What the window keeps across domain reloads, and reading it back.</summary>
    public class WindowStateTests
    {
        [Test]
        public void TheStateReadsBackAsWritten()
        {
            var state = new WindowState { SessionFolder = "Assets/Evolution/Run 1", PageSize = 6, Page = 2, Selection = { 14, 3 }, Mesh = "cube", Scene = "cornell" };
            string json = state.ToJson();
            Assert.That(json, Does.Contain("\"sessionFolder\": \"Assets/Evolution/Run 1\"").And.Contain("\"selection\": ["));
            var back = WindowState.FromJson(json, "state.json");
            Assert.That(back.ToJson(), Is.EqualTo(json));
            Assert.That(back.Selection, Is.EqualTo(new[] { 14, 3 }));
            Assert.That(WindowState.FromJson("{}", "state.json").ToJson(), Is.EqualTo(new WindowState().ToJson()), "missing members keep their defaults");
        }

        [TestCase("{ \"pageSize\": ", "state.json:1:")]
        [TestCase("{ \"pageSize\": \"many\" }", "state.json:1:")]
        [TestCase("{ \"pageSize\": 0 }", "state.json: pageSize: expected at least 1, found 0")]
        [TestCase("", "state.json: expected the window's state, found nothing")]
        public void ADamagedStateIsALocatedError(string text, string start)
        {
            Assert.That(() => WindowState.FromJson(text, "state.json"), Throws.TypeOf<FormatException>().With.Message.StartsWith(start));
        }

        [Test]
        public void AReloadAfterABreedShowsTheSamePageAndWhatIsLeftOfTheSelection()
        {
            using var temp = new TempFolder("window-reload");
            var settings = new EvolutionSettings { PopulationSize = 8, LookCheck = false };
            var model = new WindowModel(EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph }));
            model.PageSize = 3;
            model.ShowPage(1);
            var ids = model.Session.Members.Select(m => m.Id).ToList();
            model.ToggleSelection(ids[0]);
            model.ToggleSelection(ids[5]);
            var state = new WindowState();
            model.Capture(state);
            string saved = state.ToJson();
            // The breed commits, then the domain reloads: the window comes back from its state and the session on disk.
            var step = model.BreedSelected()!;
            var reloaded = new WindowModel(EvolutionSession.Open(WindowState.FromJson(saved, "state").SessionFolder!));
            reloaded.Restore(WindowState.FromJson(saved, "state"));
            Assert.That(reloaded.Session.Step, Is.EqualTo(1));
            Assert.That(reloaded.PageSize, Is.EqualTo(3));
            Assert.That(reloaded.Page, Is.EqualTo(1));
            Assert.That(reloaded.Selection, Is.EqualTo(new[] { ids[0], ids[5] }), "the parents stayed members");
            Assert.That(reloaded.Session.Members.Select(m => m.Id), Is.EqualTo(model.Session.Members.Select(m => m.Id)));
            foreach (var id in step.Added) Assert.That(reloaded.Tile(id).State, Is.EqualTo(TileState.Queued), "previews are asked for again after a reload");
        }
    }
}
