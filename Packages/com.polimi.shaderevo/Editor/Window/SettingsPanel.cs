#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Preview.Scene;
using Polimi.ShaderEvo.Core.Window;
using Polimi.ShaderEvo.Editor.Previews;
using UnityEditor;
using UnityEditor.UIElements;
using UnityEngine;
using UnityEngine.UIElements;

namespace Polimi.ShaderEvo.Editor.Window
{
    /// <summary>
    /// The window's settings: "New run" (seeds or a random start, the session folder, the population
    /// size), "Breeding" (what may change at every step: offspring, mutations, strength, expansion,
    /// tournament size, block locks) and "View" (previews per page, the elites folder, a mesh asset).
    /// Breeding settings go to the next run's form and, when a session is open, to the session.
    /// </summary>
    internal sealed class SettingsPanel : VisualElement
    {
        private readonly RunSetup setup;
        private readonly Func<Action<EvolutionSettings>, bool> changeBreeding;
        private readonly Label seeds = new Label();
        private readonly EnumField mode = new EnumField("Mode", SessionMode.Steady)
        {
            tooltip = "Steady: ShaderEvo's steady state, a few offspring per step replace unsaved members. Baseline: the original tool's algorithm, every step a new generation bred from the thumbs up (seeds only, no locks)",
        };
        private readonly Toggle random = new Toggle("Random start") { tooltip = "Start from random graphs instead of seeds" };
        private readonly TextField folder = new TextField("Session folder") { tooltip = "A new or empty folder under Assets" };
        private readonly Toggle lit = new Toggle("Lit") { tooltip = "Random graphs are lit (else unlit)" };
        private readonly EnumField pipeline = new EnumField("Pipeline", RenderPipeline.Universal) { tooltip = "The render pipeline random graphs target" };
        private readonly IntegerField offspring = new IntegerField("Offspring per step");
        private readonly IntegerField mutations = new IntegerField("Mutations per offspring");
        private readonly EnumField strength = new EnumField("Mutation strength", MutationStrength.Medium);
        private readonly Toggle expansion = new Toggle("Graph expansion");
        private readonly Toggle jitter = new Toggle("Jitter all constants")
        {
            tooltip = "Add to the mutations one that moves every unlocked constant at once; its step grows after a thumbs up on a jittered tile and shrinks after a down (off by default)",
        };
        private readonly IntegerField screen = new IntegerField("Pre-screen candidates")
        {
            tooltip = "Candidates bred per offspring (2 to 16, 0: off), of which the preference model, once it predicts your latest votes, shows the best; the status line says when it screens",
        };
        private readonly FloatField probability = new FloatField("Expansion probability") { tooltip = "How likely a mutation grows the graph (0 to 1)" };
        private readonly IntegerField tournament = new IntegerField("Tournament size");
        private readonly TextField locks = new TextField("Locked blocks");

        /// <summary>
        /// The panel over <paramref name="setup"/> and <paramref name="state"/>. <paramref name="changeBreeding"/>
        /// applies a breeding change to the open session and says whether it was accepted (true without one);
        /// <paramref name="newRun"/> starts a run from the form;
        /// <paramref name="openRun"/> opens the session already in the form's folder; <paramref name="viewChanged"/>
        /// follows a change of page size or mesh.
        /// </summary>
        public SettingsPanel(RunSetup setup, WindowState state, Func<Action<EvolutionSettings>, bool> changeBreeding, Action newRun, Action openRun, Action viewChanged)
        {
            this.setup = setup;
            this.changeBreeding = changeBreeding;
            AddToClassList("shaderevo-settings");
            var settings = setup.Settings;

            var run = new Foldout { text = "New run", value = true };
            run.Add(new Label("Seeds"));
            seeds.AddToClassList("shaderevo-seeds");
            run.Add(seeds);
            var seedField = new ObjectField("Add seed") { objectType = typeof(Shader), allowSceneObjects = false, tooltip = "A shader graph of this project to start from" };
            seedField.RegisterValueChangedCallback(change =>
            {
                if (change.newValue != null) AddSeeds(new[] { AssetDatabase.GetAssetPath(change.newValue) });
                seedField.SetValueWithoutNotify(null);
            });
            run.Add(seedField);
            var seedButtons = new VisualElement();
            seedButtons.AddToClassList("shaderevo-row");
            seedButtons.Add(new Button(() => AddSeeds(Selection.objects.Select(o => AssetDatabase.GetAssetPath(o)))) { text = "Add selected", tooltip = "Add the shader graphs selected in the Project window" });
            seedButtons.Add(new Button(() => { setup.Seeds.Clear(); ShowSeeds(); }) { text = "Clear" });
            run.Add(seedButtons);
            lit.SetValueWithoutNotify(settings.Shading == ShadingModel.Lit);
            pipeline.SetValueWithoutNotify(settings.Pipeline);
            random.RegisterValueChangedCallback(change =>
            {
                settings.Start = change.newValue ? StartMode.Random : StartMode.Seeded;
                lit.SetEnabled(change.newValue);
                pipeline.SetEnabled(change.newValue);
            });
            mode.RegisterValueChangedCallback(change => settings.Mode = (SessionMode)change.newValue);
            lit.RegisterValueChangedCallback(change => settings.Shading = change.newValue ? ShadingModel.Lit : ShadingModel.Unlit);
            pipeline.RegisterValueChangedCallback(change => settings.Pipeline = (RenderPipeline)change.newValue);
            run.Add(mode);
            run.Add(random);
            run.Add(lit);
            run.Add(pipeline);
            folder.RegisterValueChangedCallback(change => setup.SessionFolder = change.newValue);
            run.Add(folder);
            var population = new IntegerField("Population size") { value = settings.PopulationSize };
            population.RegisterValueChangedCallback(change => settings.PopulationSize = change.newValue);
            run.Add(population);
            var runButtons = new VisualElement();
            runButtons.AddToClassList("shaderevo-row");
            runButtons.Add(new Button(newRun) { text = "New run", tooltip = "Start a session in the session folder from these settings" });
            runButtons.Add(new Button(openRun) { text = "Open session", tooltip = "Open the session already in the session folder (made by this window or the shaderevo command line)" });
            run.Add(runButtons);
            Add(run);

            var breeding = new Foldout { text = "Breeding", value = true };
            Bind(offspring, s => s.Steady.OffspringPerStep, (s, v) => s.Steady.OffspringPerStep = v);
            Bind(mutations, s => s.MutationsPerOffspring, (s, v) => s.MutationsPerOffspring = v);
            Bind(tournament, s => s.Steady.TournamentSize, (s, v) => s.Steady.TournamentSize = v);
            Bind(screen, s => s.Steady.Screen ?? 0, (s, v) => s.Steady.Screen = v == 0 ? (int?)null : v);
            strength.tooltip = "Low: small steps of constants, more on the low-impact blocks. Medium: node swaps, noise and animation anywhere. High: subtrees grow and shrink on every block.";
            strength.RegisterValueChangedCallback(change => Change(s => s.Strength = (MutationStrength)change.newValue));
            expansion.RegisterValueChangedCallback(change => Change(s => s.Expansion = change.newValue));
            jitter.RegisterValueChangedCallback(change => Change(s => s.Steady.JitterConstants = change.newValue));
            probability.isDelayed = true;
            probability.RegisterValueChangedCallback(change => Change(s => s.ExpansionProbability = change.newValue));
            locks.tooltip = "Blocks no mutation or crossover changes, comma-separated, by their short names (as shaderevo info prints them): e.g. BaseColor, NormalTS. An unknown name is refused with the list of the graph's blocks";
            locks.isDelayed = true;
            locks.RegisterValueChangedCallback(change => Change(s => s.Steady.Locks = BlockLocks.Split(change.newValue)));
            breeding.Add(offspring);
            breeding.Add(mutations);
            breeding.Add(strength);
            breeding.Add(expansion);
            breeding.Add(jitter);
            breeding.Add(screen);
            breeding.Add(probability);
            breeding.Add(tournament);
            breeding.Add(locks);
            Add(breeding);

            var view = new Foldout { text = "View", value = false };
            var perPage = new IntegerField("Previews per page") { value = state.PageSize, isDelayed = true };
            perPage.RegisterValueChangedCallback(change =>
            {
                state.PageSize = Math.Max(1, change.newValue);
                perPage.SetValueWithoutNotify(state.PageSize);
                viewChanged();
            });
            view.Add(perPage);
            var elites = new TextField("Elites folder") { value = state.ElitesFolder, isDelayed = true, tooltip = "Where \"Save selected as elite\" writes .shadergraph files (under Assets)" };
            elites.RegisterValueChangedCallback(change => state.ElitesFolder = change.newValue);
            view.Add(elites);
            var mesh = new ObjectField("Preview mesh asset") { objectType = typeof(Mesh), allowSceneObjects = false, tooltip = "A mesh of the project to preview on (the grid's right-click menu switches between it and the built-in meshes)" };
            if (state.MeshAsset != null) mesh.SetValueWithoutNotify(PreviewMeshes.Find(state.MeshAsset.Name));
            mesh.RegisterValueChangedCallback(change =>
            {
                var picked = change.newValue as Mesh;
                state.MeshAsset = picked != null ? PreviewMeshes.NameOf(AssetDatabase.GetAssetPath(picked), picked) : null;
                if (state.MeshAsset != null) state.Mesh = state.MeshAsset;
                else if (!PreviewMeshes.BuiltIn.Contains(state.Mesh)) state.Mesh = MeshChoice.Sphere;
                viewChanged();
            });
            view.Add(mesh);
            Add(view);

            ShowBreeding(settings);
            ShowForm();
        }

        /// <summary>Shows the form's seeds, start and folder as <see cref="RunSetup"/> has them now (after a run started, or seeds came from the Project window).</summary>
        public void ShowForm()
        {
            mode.SetValueWithoutNotify(setup.Settings.Mode);
            random.SetValueWithoutNotify(setup.Settings.Start == StartMode.Random);
            lit.SetEnabled(random.value);
            pipeline.SetEnabled(random.value);
            folder.SetValueWithoutNotify(setup.SessionFolder);
            ShowSeeds();
        }

        /// <summary>Shows <paramref name="settings"/> (the open session's) in the breeding fields, without applying them again.</summary>
        public void ShowBreeding(EvolutionSettings settings)
        {
            offspring.SetValueWithoutNotify(settings.Steady.OffspringPerStep);
            mutations.SetValueWithoutNotify(settings.MutationsPerOffspring);
            strength.SetValueWithoutNotify(settings.Strength);
            expansion.SetValueWithoutNotify(settings.Expansion);
            jitter.SetValueWithoutNotify(settings.Steady.JitterConstants);
            screen.SetValueWithoutNotify(settings.Steady.Screen ?? 0);
            probability.SetValueWithoutNotify((float)settings.ExpansionProbability);
            tournament.SetValueWithoutNotify(settings.Steady.TournamentSize);
            locks.SetValueWithoutNotify(string.Join(", ", settings.Steady.Locks));
        }

        /// <summary>Adds the shader graphs among <paramref name="paths"/> to the seeds (others are ignored).</summary>
        public void AddSeeds(IEnumerable<string> paths)
        {
            foreach (var path in paths)
                if (path.EndsWith(".shadergraph", StringComparison.OrdinalIgnoreCase) && !setup.Seeds.Contains(path)) setup.Seeds.Add(path);
            ShowSeeds();
        }

        private void ShowSeeds() => seeds.text = setup.Seeds.Count == 0 ? "(none: add shader graphs, or choose a random start)" : string.Join("\n", setup.Seeds);

        private void Bind(IntegerField field, Func<EvolutionSettings, int> get, Action<EvolutionSettings, int> set)
        {
            field.isDelayed = true;
            field.SetValueWithoutNotify(get(setup.Settings));
            field.RegisterValueChangedCallback(change => Change(s => set(s, change.newValue)));
        }

        /// <summary>A breeding change: to the open session and, when it takes it, into the next run's form too.</summary>
        private void Change(Action<EvolutionSettings> change)
        {
            if (changeBreeding(change)) change(setup.Settings);
        }
    }
}
