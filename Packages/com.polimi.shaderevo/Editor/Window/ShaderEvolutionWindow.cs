#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Scene;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Window;
using Polimi.ShaderEvo.Editor.Previews;
using UnityEditor;
using UnityEngine;
using UnityEngine.UIElements;
using Object = UnityEngine.Object;

namespace Polimi.ShaderEvo.Editor.Window
{
    /// <summary>
    /// Tools > Shader Evolution: a view of one session on disk. Its logic is the core's
    /// <see cref="WindowModel"/> and <see cref="RunSetup"/>; this class binds UI Toolkit elements to
    /// them, calls Unity's asset database and previews, and remembers what it shows in the project's
    /// <c>UserSettings</c>, so it comes back on the same session after a domain reload or a restart.
    /// </summary>
    public sealed class ShaderEvolutionWindow : EditorWindow
    {
        private const string Title = "Shader Evolution";
        private const string StyleSheetPath = "Packages/com.polimi.shaderevo/Editor/Window/ShaderEvolution.uss";

        private string projectRoot = "";
        private WindowState state = new WindowState();
        private RunSetup? setup;
        private WindowModel? model;
        private TilePreviews? previews;
        private SettingsPanel? settings;
        private readonly Dictionary<int, TileElement> tiles = new Dictionary<int, TileElement>();
        private readonly Dictionary<WindowAction, Button> actions = new Dictionary<WindowAction, Button>();
        private VisualElement? grid;
        private Label? page;
        private Label? screening;
        private Label? status;
        private Label? lineage;
        private ScrollView? scroll;
        private RefineStripElement? strip;
        private string? problem;
        // Unity sends OnBecameVisible when the window's tab shows, also after a domain reload.
        private bool visible;
        private int progress = -1;
        // The last wave's finished entry: kept in Background Tasks until the next wave starts, so one stays, not one per wave.
        private int finished = -1;
        private double lastTick;

        /// <summary>The New run form (for the end-to-end test, which fills it as a user would).</summary>
        internal RunSetup? Setup => setup;

        /// <summary>The session shown, or null.</summary>
        internal WindowModel? Model => model;

        /// <summary>What the window remembers (the elites folder among it).</summary>
        internal WindowState State => state;

        /// <summary>What went wrong outside the model, as the status line shows it, or null.</summary>
        internal string? Problem => problem;

        /// <summary>Opens the window (menu Tools > Shader Evolution).</summary>
        [MenuItem("Tools/Shader Evolution", false, 2000)]
        public static void ShowWindow() => GetWindow<ShaderEvolutionWindow>(Title);

        /// <summary>Opens the window and starts a run from the shader graphs at <paramref name="seeds"/> (asset paths) with the window's settings.</summary>
        public static void EvolveFrom(IReadOnlyList<string> seeds)
        {
            var window = GetWindow<ShaderEvolutionWindow>(Title);
            window.setup!.Seeds.Clear();
            window.setup.Settings.Start = StartMode.Seeded;
            window.setup.Seeds.AddRange(seeds);
            window.settings?.ShowForm();
            window.NewRun();
        }

        private void OnEnable()
        {
            projectRoot = Path.GetDirectoryName(Application.dataPath) ?? ".";
            // Path.GetFullPath is Unity's resolution of asset paths: Packages/... wherever the package is installed.
            setup = new RunSetup(projectRoot, Path.GetFullPath);
            // Random graphs target the project's pipeline unless the user picks another.
            setup.Settings.Pipeline = PipelineSupport.FromActiveTag(ShaderCompilation.ActivePipelineTag) ?? setup.Settings.Pipeline;
            try
            {
                state = WindowState.Load(StatePath);
            }
            catch (Exception e) when (e is FormatException || e is IOException || e is UnauthorizedAccessException)
            {
                Debug.LogWarning($"Shader Evolution starts afresh: {e.Message}");
                state = new WindowState();
            }
            EditorApplication.update += OnEditorUpdate;
            Guard(() =>
            {
                if (state.SessionFolder != null && !Open(state.SessionFolder)) state.SessionFolder = null;
            });
        }

        private void OnDisable()
        {
            EditorApplication.update -= OnEditorUpdate;
            try
            {
                SaveState();
            }
            finally
            {
                // The preview scene must be cleaned up before the domain reloads, whatever happened.
                strip?.Release();
                previews?.Dispose();
                previews = null;
                // Interrupted work leaves no entry behind in the Background Tasks window; it resumes in OnEnable.
                if (progress >= 0) Progress.Remove(progress);
                progress = -1;
                RemoveFinished();
            }
        }

        private void OnBecameVisible() => visible = true;

        private void OnBecameInvisible() => visible = false;

        private void CreateGUI()
        {
            var root = rootVisualElement;
            var style = AssetDatabase.LoadAssetAtPath<StyleSheet>(StyleSheetPath);
            if (style != null) root.styleSheets.Add(style);
            root.AddToClassList("shaderevo-window");

            var toolbar = new VisualElement();
            toolbar.AddToClassList("shaderevo-row");
            AddAction(toolbar, WindowAction.BreedSelected, "Breed selected", "Two parents you selected make the offspring (baseline mode: a new generation from the selected)", () => Step(m => m.BreedSelected()));
            AddAction(toolbar, WindowAction.Breed, "Breed", "Tournament selection on the scores picks the parents (baseline mode: a new generation from the thumbs up)", () => Step(m => m.BreedTournament()));
            AddAction(toolbar, WindowAction.Undo, "Undo", "Take the last step back", () => Step(m => m.Undo()));
            AddAction(toolbar, WindowAction.SaveSelected, "Save selected as elite", "Write the selected individuals into the elites folder as .shadergraph files", SaveSelected);
            AddAction(toolbar, WindowAction.OpenInShaderGraph, "Open in Shader Graph", "Open the selected individuals' graphs", () => ForSelectedAssets(o => AssetDatabase.OpenAsset(o)));
            AddAction(toolbar, WindowAction.ShowInProject, "Show in Project", "Select the selected individuals' graphs in the Project window", ShowInProject);
            AddAction(toolbar, WindowAction.CancelPreviews, "Cancel previews", "Stop compiling shaders; tiles keep their instant pictures until the next step", () => Act(m => m.CancelPreviews()));
            root.Add(toolbar);

            var body = new VisualElement();
            body.AddToClassList("shaderevo-body");
            var side = new ScrollView();
            side.AddToClassList("shaderevo-side");
            settings = new SettingsPanel(setup!, state, ChangeBreeding, () => Guard(NewRun), () => Guard(() => { Open(setup!.SessionFolder); Refresh(); }), ViewChanged);
            side.Add(settings);
            var lineageFold = new Foldout { text = "Lineage of the selected individual", value = true };
            lineage = new Label();
            lineage.AddToClassList("shaderevo-lineage");
            lineageFold.Add(lineage);
            side.Add(lineageFold);
            body.Add(side);

            var main = new VisualElement();
            main.AddToClassList("shaderevo-main");
            var stripBar = new VisualElement();
            stripBar.AddToClassList("shaderevo-row");
            AddAction(stripBar, WindowAction.FinishRefine, "Keep refined", "Close the refine: the last variant picked takes the tile's place (Undo takes it back)", () => Step(m => m.FinishRefine()));
            AddAction(stripBar, WindowAction.CancelRefine, "Cancel refine", "Close the refine without changing the population", () => Act(m => m.CancelRefine()));
            strip = new RefineStripElement(variant => Act(m => m.PickVariant(variant)), stripBar);
            main.Add(strip);
            scroll = new ScrollView();
            scroll.AddToClassList("shaderevo-grid-scroll");
            scroll.AddManipulator(new ContextualMenuManipulator(FillViewMenu));
            grid = new VisualElement();
            grid.AddToClassList("shaderevo-grid");
            scroll.Add(grid);
            main.Add(scroll);
            var pager = new VisualElement();
            pager.AddToClassList("shaderevo-row");
            pager.Add(new Button(() => Act(m => m.ShowPage(m.Page - 1))) { text = "<", tooltip = "Previous page" });
            page = new Label();
            pager.Add(page);
            pager.Add(new Button(() => Act(m => m.ShowPage(m.Page + 1))) { text = ">", tooltip = "Next page" });
            screening = new Label { tooltip = "The preference model's pre-screen of offspring (the Screen setting) and how well it predicts your latest votes" };
            screening.AddToClassList("shaderevo-screening");
            pager.Add(screening);
            main.Add(pager);
            body.Add(main);
            root.Add(body);

            status = new Label();
            status.AddToClassList("shaderevo-status");
            root.Add(status);
            if (model != null) settings.ShowBreeding(model.Session.Settings);
            Refresh();
        }

        private string StatePath => Path.Combine(projectRoot, WindowState.ProjectFile);

        /// <summary>Opens the session in <paramref name="folder"/> (an asset path under Assets); false, with the reason in the status line, when it cannot.</summary>
        private bool Open(string folder)
        {
            string? asset = AssetPaths.FromFull(projectRoot, AssetPaths.Full(projectRoot, folder));
            if (asset == null || AssetPaths.FolderProblem(asset, "session folder") != null)
            {
                problem = $"Cannot open \"{folder}\": the window shows sessions under Assets, where Unity imports their shaders";
                return false;
            }
            try
            {
                Show(EvolutionSession.Open(AssetPaths.Full(projectRoot, asset), null, Resources()));
                return true;
            }
            catch (Exception e) when (e is EvolutionException || e is ShaderGraphFormatException || e is IOException || e is UnauthorizedAccessException)
            {
                problem = $"Could not open the session in \"{asset}\": {e.Message}";
                return false;
            }
        }

        private void NewRun()
        {
            try
            {
                Show(setup!.Start(Resources()));
                setup.SessionFolder = AssetPaths.FreeFolder(projectRoot, RunSetup.DefaultParent, "Run");
                settings?.ShowForm();
                Refresh();
            }
            catch (Exception e) when (e is EvolutionException || e is IOException || e is UnauthorizedAccessException)
            {
                problem = e.Message;
                Refresh();
            }
        }

        private void Show(EvolutionSession session)
        {
            previews?.Dispose();
            previews = new TilePreviews(projectRoot, Resources());
            model = new WindowModel(session);
            model.Restore(state.SessionFolder != null && SameFolder(state.SessionFolder, session.Folder) ? state : new WindowState { PageSize = state.PageSize });
            previews.View(state.Mesh, state.Scene);
            problem = null;
            foreach (var tile in tiles.Values) tile.RemoveFromHierarchy();
            tiles.Clear();
            settings?.ShowBreeding(session.Settings);
            SaveState();
        }

        /// <summary>The textures and sub-graphs of the project (found through the asset database), for instant previews.</summary>
        private static ProjectResources Resources() => new ProjectResources(new UnityAssetLocator(), UnityImageDecoder.Decode);

        private bool SameFolder(string a, string b) => Path.GetFullPath(AssetPaths.Full(projectRoot, a)) == Path.GetFullPath(AssetPaths.Full(projectRoot, b));

        /// <summary>A breeding change for the open session; whether it took it (true without a session).</summary>
        private bool ChangeBreeding(Action<EvolutionSettings> change)
        {
            if (model == null) return true;
            bool taken = false;
            Guard(() =>
            {
                model.ChangeSettings(change);
                taken = model.Message == null;
                if (!taken) settings?.ShowBreeding(model.Session.Settings);
            });
            Refresh();
            return taken;
        }

        private void ViewChanged() => Guard(() =>
        {
            if (model != null) model.PageSize = state.PageSize;
            previews?.View(state.Mesh, state.Scene);
            SaveState();
            Refresh();
        });

        private void FillViewMenu(ContextualMenuPopulateEvent menu)
        {
            var meshes = PreviewMeshes.BuiltIn.ToList();
            if (state.MeshAsset != null) meshes.Add(state.MeshAsset);
            foreach (var mesh in meshes)
            {
                menu.menu.AppendAction("Mesh/" + mesh.Title, _ => { state.Mesh = mesh; ViewChanged(); },
                    _ => state.Mesh == mesh ? DropdownMenuAction.Status.Checked : DropdownMenuAction.Status.Normal);
            }
            if (state.MeshAsset == null) menu.menu.AppendAction("Mesh/Your own: choose it in View > Preview mesh asset", _ => { }, _ => DropdownMenuAction.Status.Disabled);
            foreach (var scene in PreviewScene.All)
                menu.menu.AppendAction("Scene/" + scene.Title, _ => { state.Scene = scene; ViewChanged(); },
                    _ => state.Scene == scene ? DropdownMenuAction.Status.Checked : DropdownMenuAction.Status.Normal);
        }

        private void AddAction(VisualElement bar, WindowAction action, string label, string tip, Action click)
        {
            var button = new Button(() => Guard(click)) { text = label, tooltip = tip };
            actions[action] = button;
            bar.Add(button);
        }

        /// <summary>A click that changes the population: the model takes the step, Unity imports the offspring on the next frame.</summary>
        private void Step(Func<WindowModel, StepOutcome?> step) => Act(m => step(m));

        /// <summary>What every click on the session does (the tiles', the pager's, the actions'): the action, then the state saved and the view refreshed.</summary>
        internal void Act(Action<WindowModel> action) => Guard(() =>
        {
            if (model == null) return;
            problem = null;
            action(model);
            SaveState();
            Refresh();
        });

        /// <summary>
        /// Runs a click or a tick: what the core did not expect (a bug, or Unity refusing something) goes to
        /// the status line and, with its stack, to the console as a warning, instead of escaping into Unity.
        /// </summary>
        private void Guard(Action action)
        {
            try
            {
                action();
            }
            catch (Exception e)
            {
                problem = $"{e.GetType().Name}: {e.Message}";
                Debug.LogWarning($"Shader Evolution: {e}");
                Refresh();
            }
        }

        /// <summary>"Save selected as elite": into the elites folder, each file imported.</summary>
        internal void SaveSelected()
        {
            if (model == null) return;
            if (AssetPaths.FolderProblem(state.ElitesFolder, "elites folder") is string bad)
            {
                problem = bad;
                Refresh();
                return;
            }
            var saved = model.SaveSelected(AssetPaths.Full(projectRoot, state.ElitesFolder));
            foreach (var path in saved)
                if (AssetPaths.FromFull(projectRoot, path) is string asset) AssetDatabase.ImportAsset(asset);
            SaveState();
            Refresh();
        }

        private void ShowInProject()
        {
            var found = new List<Object>();
            ForSelectedAssets(found.Add);
            if (found.Count == 0) return;
            Selection.objects = found.ToArray();
            EditorGUIUtility.PingObject(found[0]);
        }

        private void ForSelectedAssets(Action<Object> use)
        {
            if (model == null || !model.CanUseSelection) return;
            foreach (var file in model.SelectedFiles())
            {
                var asset = AssetPaths.FromFull(projectRoot, file) is string path ? AssetDatabase.LoadMainAssetAtPath(path) : null;
                if (asset != null) use(asset);
            }
        }

        private void OnEditorUpdate()
        {
            // A few ticks a second are enough for compiles and the light, and keep the editor's idle loop free.
            double now = EditorApplication.timeSinceStartup;
            if (model == null || previews == null || now - lastTick < 0.1) return;
            lastTick = now;
            if (!previews.Busy(model) && progress < 0) return;
            // Hidden, the tab skips the moving light's frames, but not compiles or imports in progress.
            if (!visible && previews.Scene.LightMoves && model.NextPreview() == null && !previews.Compiling(model)) return;
            Guard(() =>
            {
                var change = previews.Tick(model, now);
                ReportProgress();
                if (change == TickChange.Tiles) Refresh();
                else if (change == TickChange.Pictures) RefreshPictures();
            });
        }

        /// <summary>Unity's progress report of the GPU previews, cancellable from the Background Tasks window.</summary>
        private void ReportProgress()
        {
            var (done, total) = model!.PreviewProgress;
            bool working = !model.PreviewsCancelled && done < total;
            if (working && progress < 0)
            {
                RemoveFinished();
                progress = Progress.Start(Title, model.ProgressText);
                Progress.RegisterCancelCallback(progress, () =>
                {
                    model?.CancelPreviews();
                    progress = -1;
                    Refresh();
                    return true;
                });
            }
            if (progress < 0) return;
            if (working) Progress.Report(progress, done, total, model.ProgressText);
            else EndProgress(model.PreviewsCancelled ? Progress.Status.Canceled : Progress.Status.Succeeded);
        }

        private void EndProgress(Progress.Status how)
        {
            if (progress < 0) return;
            Progress.Finish(progress, how);
            finished = progress;
            progress = -1;
        }

        private void RemoveFinished()
        {
            if (finished >= 0) Progress.Remove(finished);
            finished = -1;
        }

        private void SaveState()
        {
            if (model != null)
            {
                model.Capture(state);
                state.SessionFolder = AssetPaths.FromFull(projectRoot, model.Session.Folder) ?? model.Session.Folder;
            }
            try
            {
                state.Save(StatePath);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                Debug.LogWarning($"Shader Evolution could not save its state to {StatePath}: {e.Message}");
            }
        }

        /// <summary>Shows new pictures in the page's tiles (a light that moves), nothing else.</summary>
        private void RefreshPictures()
        {
            if (model == null || previews == null) return;
            foreach (var tile in tiles.Values) tile.ShowPicture(previews.Picture(model, tile.Id));
        }

        /// <summary>Shows the model: the page's tiles, the enabled actions, the status line and the lineage.</summary>
        private void Refresh()
        {
            if (grid == null || status == null || page == null || lineage == null || screening == null) return;
            if (model == null || previews == null)
            {
                strip?.Release();
                strip?.EnableInClassList("shaderevo-hidden", true);
                foreach (var button in actions.Values) button.SetEnabled(false);
                page.text = "No session: choose seeds or a random start, then New run";
                status.text = problem ?? "";
                screening.text = "";
                return;
            }
            foreach (var pair in actions) pair.Value.SetEnabled(model.IsEnabled(pair.Key));
            strip?.Show(model, previews);

            var shown = model.PageMembers.Select(m => m.Id).ToList();
            foreach (var id in tiles.Keys.Where(id => !shown.Contains(id)).ToList())
            {
                tiles[id].RemoveFromHierarchy();
                tiles.Remove(id);
            }
            bool reorder = false;
            foreach (var id in shown)
            {
                if (!tiles.TryGetValue(id, out var tile))
                {
                    tile = new TileElement(id, clicked => Act(m => m.ToggleSelection(clicked)), (rated, vote) => Act(m => m.Rate(rated, vote)),
                        liked => Step(m => m.MoreLikeThis(liked)), refined => Act(m => m.Refine(refined)));
                    tiles[id] = tile;
                    reorder = true;
                }
                tile.Show(model, previews.Picture(model, id));
            }
            // Re-adding a tile resets its hover and click state, so the grid is rebuilt only when its order changes.
            if (reorder || grid.childCount != shown.Count || shown.Where((id, i) => grid[i] != tiles[id]).Any())
            {
                grid.Clear();
                foreach (var id in shown) grid.Add(tiles[id]);
            }
            page.text = $"Page {model.Page + 1} of {model.PageCount} · {model.Session.Members.Count} individuals · step {model.Session.Step}";
            status.text = problem ?? model.Message ?? previews.MeshProblem ?? model.ProgressText;
            screening.text = model.ScreeningText;
            lineage.text = model.Selection.Count > 0 ? model.Lineage(model.Selection[model.Selection.Count - 1]) : "Select a tile to see where it comes from.";
        }
    }
}
