using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Metrics;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// The benchmark's targets, drawn from the corpus by a fixed rule so anyone gets the same list. Per project
    /// (folder, in order), its usable graphs: the URP shader graphs of at most <see cref="MaxNodes"/> nodes that
    /// load as seeds and whose preview is no wasted tile (a texture or custom function the renderer cannot run gets
    /// the same stand-in in every individual, so distances stay comparable). Two kinds of target:
    /// <list type="bullet">
    /// <item><b>Same-project</b>: every ordered pair of usable graphs whose previews are between <see cref="Nearest"/>
    /// and <see cref="Farthest"/> apart as the simulated user sees them (<see cref="UserEyes"/>); per project the pair
    /// nearest to <see cref="Aim"/>, then the next, round-robin over projects, no graph a target twice.</item>
    /// <item><b>Edited</b>: per project, one seed (the seed of its best same-project pair, else its first usable graph)
    /// and three targets made from it by <see cref="EditCounts"/> random edits (<see cref="TargetEditor"/>), the
    /// operators alternating between the two modes by project and count so each mode makes half; in rounds over the
    /// projects, each round a count per project, so any first n are spread over projects and counts. A target the
    /// simulated user can hardly tell from its seed (nearer than <see cref="SeedLookAlike"/>) or whose preview is a
    /// wasted tile is dropped, counted, and made again with the slot's next generator (<see cref="SlotTries"/>).</item>
    /// </list>
    /// </summary>
    internal static class SuiteTargets
    {
        /// <summary>Bigger graphs make each step slower than a benchmark of hundreds of sessions can afford.</summary>
        public const int MaxNodes = 100;

        /// <summary>Pairs nearer than this are nearly done before the user starts.</summary>
        public const double Nearest = 0.2;

        /// <summary>Pairs farther than this have little in common to evolve from.</summary>
        public const double Farthest = 0.7;

        /// <summary>The distance the rule prefers.</summary>
        public const double Aim = 0.45;

        /// <summary>The edits that make a project's three edited targets: graded difficulty.</summary>
        public static readonly IReadOnlyList<int> EditCounts = new[] { 2, 4, 8 };

        /// <summary>
        /// Generators tried per slot (project, count, maker) before the slot stays empty: edits a person could not see
        /// (a block the target ignores) or that leave a wasted tile are common, and a dropped target would otherwise
        /// leave the two makers unbalanced.
        /// </summary>
        public const int SlotTries = 3;

        /// <summary>
        /// An edited target nearer its seed than this is its look-alike and is dropped: at the suite's relative
        /// threshold the user would have to tell apart tiles under half this far from the target, which the
        /// look check itself calls the same picture below 0.01, and a noisy user (0.03) misranks half the time.
        /// </summary>
        public const double SeedLookAlike = 0.04;

        /// <summary>The targets, and the edited targets dropped with why.</summary>
        public sealed class Choice
        {
            /// <summary>The chosen targets: the same-project pairs, then the edited targets.</summary>
            public List<SuiteTarget> Targets { get; } = new List<SuiteTarget>();

            /// <summary>The edited targets dropped: what they would have been, and why.</summary>
            public List<(string Target, string Reason)> Dropped { get; } = new List<(string, string)>();
        }

        /// <summary>
        /// Up to <paramref name="pairCount"/> same-project pairs and <paramref name="editedCount"/> edited targets (all
        /// when null) from the corpus under <paramref name="corpus"/> (the folder holding MANIFEST.tsv and files/).
        /// </summary>
        public static Choice Choose(string corpus, int pairCount, int? editedCount)
        {
            string manifest = Path.Combine(corpus, "MANIFEST.tsv");
            if (!File.Exists(manifest)) throw new IOException($"{manifest}: not found; --corpus must name the corpus folder (with MANIFEST.tsv and files/)");
            var rows = File.ReadAllLines(manifest).Skip(1).Select(l => l.Split('\t')).Where(c => c.Length > 9).ToList();
            var projects = new List<Project>();
            var validator = new GraphValidator(NodeCatalog.Default);
            foreach (var group in rows.GroupBy(c => c[0].Split('/')[1]).OrderBy(g => g.Key, StringComparer.Ordinal))
            {
                PreviewJudge? judge = null;
                var usable = new List<(string Path, GraphDocument Graph)>();
                foreach (var row in group.OrderBy(c => c[0], StringComparer.Ordinal))
                {
                    if (!row[0].EndsWith(".shadergraph", StringComparison.Ordinal) || !row[8].Contains("URP")) continue;
                    if (!int.TryParse(row[7], NumberStyles.None, CultureInfo.InvariantCulture, out int nodes) || nodes > MaxNodes) continue;
                    string path = Path.Combine(corpus, row[0]);
                    judge ??= new PreviewJudge(SessionOptions.Resources(path));
                    if (Usable(path, validator, judge) is GraphDocument graph) usable.Add((row[0].Substring("files/".Length), graph));
                }
                if (usable.Count > 0) projects.Add(new Project(group.Key, judge!, usable));
            }
            var choice = new Choice();
            choice.Targets.AddRange(SameProject(projects, pairCount));
            Edited(projects, editedCount, choice);
            return choice;
        }

        /// <summary>A project's usable graphs and its same-project pairs, best first.</summary>
        private sealed class Project
        {
            public Project(string name, PreviewJudge judge, List<(string Path, GraphDocument Graph)> usable)
            {
                Name = name;
                Judge = judge;
                Usable = usable;
                foreach (var target in usable)
                {
                    var eyes = new UserEyes(target.Graph, judge);
                    foreach (var seed in usable)
                    {
                        if (seed.Path == target.Path) continue;
                        double distance = eyes.Distance(seed.Graph);
                        if (distance >= Nearest && distance <= Farthest)
                            Pairs.Add(new SuiteTarget(TargetKind.SameProject, name, seed.Path, target.Path, target.Graph, distance));
                    }
                }
                Pairs = Pairs.OrderBy(p => Math.Abs(p.Distance - Aim)).ThenBy(p => p.Seed, StringComparer.Ordinal).ThenBy(p => p.Name, StringComparer.Ordinal).ToList();
            }

            public string Name { get; }
            public PreviewJudge Judge { get; }
            public List<(string Path, GraphDocument Graph)> Usable { get; }
            public List<SuiteTarget> Pairs { get; } = new List<SuiteTarget>();

            /// <summary>Where the project's edited targets start from.</summary>
            public (string Path, GraphDocument Graph) EditSeed => Pairs.Count > 0 ? Usable.First(u => u.Path == Pairs[0].Seed) : Usable[0];
        }

        private static List<SuiteTarget> SameProject(List<Project> projects, int count)
        {
            var lists = projects.Where(p => p.Pairs.Count > 0).Select(p => p.Pairs.ToList()).ToList();
            var chosen = new List<SuiteTarget>();
            var targets = new HashSet<string>(StringComparer.Ordinal);
            while (chosen.Count < count && lists.Any(l => l.Count > 0))
                foreach (var list in lists)
                {
                    var next = list.FirstOrDefault(p => !targets.Contains(p.Name));
                    list.RemoveAll(p => targets.Contains(p.Name) || p == next);
                    if (next == null || chosen.Count == count) continue;
                    chosen.Add(next);
                    targets.Add(next.Name);
                }
            return chosen;
        }

        private static void Edited(List<Project> projects, int? count, Choice choice)
        {
            var library = Simulations.SampleLibrary().Select(EvolveOptions.LoadSeed).ToList();
            var validator = new GraphValidator(NodeCatalog.Default);
            var editors = new Dictionary<SessionMode, TargetEditor>();
            TargetEditor EditorOf(SessionMode mode) => editors.TryGetValue(mode, out var known) ? known
                : editors[mode] = new TargetEditor(BreedingSchemes.For(mode, NodeCatalog.Default, null, () => library), validator);
            int made = 0;
            for (int round = 0; round < EditCounts.Count; round++)
                for (int p = 0; p < projects.Count; p++)
                {
                    if (count is int limit && made >= limit) return;
                    var project = projects[p];
                    int level = (p + round) % EditCounts.Count;
                    int edits = EditCounts[level];
                    var mode = (p + level) % 2 == 0 ? SessionMode.Steady : SessionMode.Baseline;
                    var seed = project.EditSeed;
                    var target = EditedTarget(project, seed, edits, mode, p, EditorOf(mode), choice);
                    if (target == null) continue;
                    choice.Targets.Add(target);
                    made++;
                }
        }

        /// <summary>
        /// The edited target of one slot (project, count, maker): the first of <see cref="SlotTries"/> generators whose
        /// target is kept; each one dropped is counted with why.
        /// </summary>
        private static SuiteTarget? EditedTarget(Project project, (string Path, GraphDocument Graph) seed, int edits, SessionMode mode, int place, TargetEditor editor, Choice choice)
        {
            for (int attempt = 0; attempt < SlotTries; attempt++)
            {
                // Its own generator, from the project's place, the count and the attempt: recorded with the target.
                int rng = 1000 * (place + 1) + 100 * attempt + edits;
                string name = $"{Path.GetFileNameWithoutExtension(seed.Path)} + {edits} {BreedingSchemes.Name(mode)} edits (rng {rng})";
                string what = $"{project.Name}/{name}";
                var edited = editor.Edit(seed.Graph, edits, rng);
                if (edited == null)
                {
                    choice.Dropped.Add((what, $"no valid graph with {edits} edits in {TargetEditor.Tries} tries"));
                    continue;
                }
                var (graph, operations) = edited.Value;
                if (ImageMetrics.Degenerate(project.Judge.Preview(graph, GraphFingerprint.Of(graph))) is string wasted)
                {
                    choice.Dropped.Add((what, "its preview is a wasted tile: " + wasted));
                    continue;
                }
                double distance = new UserEyes(graph, project.Judge).Distance(seed.Graph);
                if (distance < SeedLookAlike)
                {
                    choice.Dropped.Add((what, $"the seed's look-alike ({distance.ToString("0.000", CultureInfo.InvariantCulture)} apart)"));
                    continue;
                }
                return new SuiteTarget(TargetKind.Edited, project.Name, seed.Path, name, graph, distance, edits, mode, rng, operations);
            }
            return null;
        }

        /// <summary>A graph the benchmark can use (it loads as a seed and its tile is no wasted one), or null when it cannot.</summary>
        private static GraphDocument? Usable(string path, GraphValidator validator, PreviewJudge judge)
        {
            try
            {
                var document = SeedLoader.Load(path, validator);
                return ImageMetrics.Degenerate(judge.Preview(document, GraphFingerprint.Of(document))) != null ? null : document;
            }
            catch (Exception e) when (e is EvolutionException || e is Core.ShaderGraphFormatException || e is IOException || e is InvalidDataException)
            {
                return null;
            }
        }
    }
}
