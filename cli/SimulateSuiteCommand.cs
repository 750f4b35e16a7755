using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo simulate-suite --corpus DIR --out DIR</c>: the benchmark of thumbs to target. Its targets
    /// (<see cref="SuiteTargets"/>: same-project pairs and seeds' edited targets), each run with several
    /// random-generator seeds per mode and at each noise level; every run goes to runs.tsv, the targets to
    /// targets.tsv (the edited ones' graphs to targets/), and the tables, paired statistics and plots to
    /// summary.md, success-noise-T.svg and distance-noise-T.svg (<see cref="SuiteReport"/>). <c>--quick</c> is a
    /// subset for a check in minutes.
    /// </summary>
    internal static class SimulateSuiteCommand
    {
        /// <summary>
        /// The suite's success threshold, per target: this fraction of the distance between the seed's preview and
        /// the target's. Targets lie 0.04 to 0.7 from their seeds, so one absolute threshold would make some trivial
        /// and others impossible; the fraction was chosen from calibration runs (docs/thumbs-to-target.md).
        /// </summary>
        public const double RelativeThreshold = 0.5;

        /// <summary>What <c>--quick</c> runs: this many same-project pairs and edited targets, this many seeds per target and mode.</summary>
        public const int QuickPairs = 3, QuickEdited = 3, QuickRuns = 2;

        public static Command Create()
        {
            var corpus = new Option<string>("--corpus") { Description = "The corpus folder (MANIFEST.tsv and files/)", DefaultValueFactory = _ => "../shared/corpus" };
            var output = new Option<string>("--out") { Description = "Folder for the results (created if missing; its summary.md, runs.tsv, targets.tsv, targets/ and plots are replaced)", Required = true };
            var pairs = new Option<int>("--pairs") { Description = "Same-project target and seed pairs (0 or more)", DefaultValueFactory = _ => 20 };
            var edited = new Option<int?>("--edited") { Description = "Edited targets (default: all, three per project with a usable seed)" };
            var runs = new Option<int>("--runs") { Description = "Random-generator seeds per target and mode (1..N)", DefaultValueFactory = _ => 3 };
            var budget = new Option<int>("--budget") { Description = "Actions per session (also its step limit)", DefaultValueFactory = _ => 40 };
            var population = new Option<int>("--population") { Description = "Population size", DefaultValueFactory = _ => 10 };
            var threshold = new Option<double>("--threshold") { Description = "Success: a preview within this fraction of the seed's own distance to the target", DefaultValueFactory = _ => RelativeThreshold };
            var jobs = new Option<int>("--jobs") { Description = "Sessions run at once", DefaultValueFactory = _ => 1 };
            var targetsOnly = new Option<bool>("--targets-only") { Description = "Only choose, write and print the targets" };
            var modes = new Option<string>("--modes") { Description = "The modes to run, comma-separated", DefaultValueFactory = _ => "steady,baseline" };
            var offspring = new Option<int>("--offspring") { Description = "Offspring per steady-state step (ShaderEvo's default: 2)", DefaultValueFactory = _ => 2 };
            var quick = new Option<bool>("--quick") { Description = $"A quick subset: the first {QuickPairs} pairs and {QuickEdited} edited targets, {QuickRuns} seeds each (overrides --pairs, --edited and --runs)" };
            var user = new SimulateUserOptions(severalNoises: true);
            var command = new Command("simulate-suite", "Benchmark: simulated users reach targets (other graphs of the seed's project, and the seed after random edits) in steady and baseline mode; writes tables, paired statistics, and plots of success against user-seconds and of distance against actions.")
            {
                corpus, output, pairs, edited, runs, budget, population, threshold, jobs, targetsOnly, modes, offspring, quick,
            };
            foreach (var option in user.All) command.Options.Add(option);
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                bool isQuick = result.GetValue(quick);
                var plan = new SuitePlan
                {
                    Corpus = result.GetValue(corpus)!,
                    Output = result.GetValue(output)!,
                    Pairs = isQuick ? QuickPairs : result.GetValue(pairs),
                    Edited = isQuick ? QuickEdited : result.GetValue(edited),
                    Runs = isQuick ? QuickRuns : result.GetValue(runs),
                    Budget = result.GetValue(budget),
                    Population = result.GetValue(population),
                    Threshold = result.GetValue(threshold),
                    Jobs = result.GetValue(jobs),
                    Offspring = result.GetValue(offspring),
                    Noises = user.Noises(result),
                    Modes = Modes(result.GetValue(modes)!),
                    Steady = steady => user.ApplySession(result, steady),
                };
                return Run(plan, result.GetValue(targetsOnly), (rng, noise) =>
                {
                    var rule = new UserRule();
                    user.Apply(result, rule, rng, noise);
                    return rule;
                });
            }));
            return command;
        }

        private static List<SessionMode> Modes(string list) =>
            list.Split(',').Select(m => m.Trim()).Select(m => BreedingSchemes.FromName(m)
                ?? throw new ArgumentException($"--modes {list}: expected steady, baseline or both, comma-separated")).Distinct().ToList();

        /// <summary>Runs the suite; <paramref name="userFor"/> gives a run's user for its random-generator seed and noise level.</summary>
        private static int Run(SuitePlan plan, bool targetsOnly, Func<int, double, UserRule> userFor)
        {
            if (plan.Pairs < 0 || plan.Edited < 0) throw new ArgumentException("--pairs and --edited must be 0 or more");
            if (plan.Runs < 1 || plan.Budget < 1 || plan.Jobs < 1) throw new ArgumentException("--runs, --budget and --jobs must be at least 1");
            if (!(plan.Threshold > 0 && plan.Threshold < 1)) throw new ArgumentException($"--threshold {plan.Threshold}: expected a fraction between 0 and 1");
            foreach (double noise in plan.Noises)
                if (userFor(1, noise).Problems() is var problems && problems.Count > 0) throw new ArgumentException("bad simulated user: " + string.Join("; ", problems));
            var clock = Stopwatch.StartNew();
            var choice = SuiteTargets.Choose(plan.Corpus, plan.Pairs, plan.Edited);
            if (choice.Targets.Count == 0) throw new ArgumentException($"{plan.Corpus}: no target could be chosen");
            Directory.CreateDirectory(plan.Output);
            string targetText = WriteTargets(plan.Output, choice);
            Console.WriteLine($"{choice.Targets.Count} targets chosen and {choice.Dropped.Count} dropped in {clock.Elapsed.TotalSeconds:0} s ({Path.Combine(plan.Output, "targets.tsv")})");
            if (targetsOnly)
            {
                Console.Write(targetText);
                return 0;
            }
            var library = Simulations.SampleLibrary();
            string files = Path.Combine(plan.Corpus, "files");
            var targets = choice.Targets;
            var work = (from noise in plan.Noises from i in Enumerable.Range(0, targets.Count) from mode in plan.Modes from rng in Enumerable.Range(1, plan.Runs) select (noise, i, mode, rng)).ToList();
            var rows = new SuiteRun?[work.Count];
            int done = 0;
            Parallel.For(0, work.Count, new ParallelOptions { MaxDegreeOfParallelism = plan.Jobs }, k =>
            {
                var (noise, i, mode, rng) = work[k];
                var target = targets[i];
                var watch = Stopwatch.StartNew();
                // The user saves what has come halfway from the threshold to the seed's distance, and stops at the threshold.
                var rule = userFor(rng, noise);
                rule.Budget = rule.MaxSteps = plan.Budget;
                rule.Threshold = plan.Threshold * target.Distance;
                rule.SaveDistance = (1 + plan.Threshold) / 2 * target.Distance;
                // As the threshold, the refine distance is a fraction of the seed's own distance here.
                rule.RefineWithin = Math.Min(1, rule.RefineWithin * target.Distance);
                var run = Simulations.Run(target.Copy(), new[] { Path.Combine(files, target.Seed) }, library, mode, null, plan.Population, rng, rule, plan.Offspring, plan.Steady);
                rows[k] = new SuiteRun(noise, i + 1, target, mode, rng, run, watch.Elapsed.TotalSeconds);
                int finished = System.Threading.Interlocked.Increment(ref done);
                lock (rows)
                    Console.WriteLine($"[{finished}/{work.Count}] noise {N(noise)} target {i + 1} ({target.KindName}) {BreedingSchemes.Name(mode)} rng {rng}: {(run.Reached ? "reached" : "not reached")} in {run.Actions} actions, {run.TilesSeen} tiles seen, {S(run.UserSeconds)} user-seconds, {run.Steps} steps, best {F(run.BestDistance)} ({watch.Elapsed.TotalSeconds:0.0} s)");
            });
            var all = rows.Select(r => r!).ToList();
            var runText = new StringBuilder("noise\ttarget\tkind\tproject\tmode\trng\treached\tactions\tsteps\ttiles\tuserSeconds\tbest\tbestRelative\tseconds\tstop\n");
            foreach (var r in all)
                runText.Append($"{N(r.Noise)}\t{r.Number}\t{r.Target.KindName}\t{r.Target.Project}\t{BreedingSchemes.Name(r.Mode)}\t{r.Rng}\t{(r.Result.Reached ? 1 : 0)}\t{r.Result.Actions}\t{r.Result.Steps}\t{r.Result.TilesSeen}\t{S(r.Result.UserSeconds)}\t"
                    + $"{F(r.Result.BestDistance)}\t{F(r.Result.BestDistance / r.Target.Distance)}\t{r.Seconds.ToString("0.0", CultureInfo.InvariantCulture)}\t{r.Result.Stop}\n");
            AtomicFile.WriteAllBytes(Path.Combine(plan.Output, "runs.tsv"), Encoding.UTF8.GetBytes(runText.ToString()));
            var report = new SuiteReport(plan, choice, all, userFor(1, plan.Noises[0]));
            report.Write(clock.Elapsed);
            Console.Write(File.ReadAllText(Path.Combine(plan.Output, "summary.md")));
            return 0;
        }

        /// <summary>Writes targets.tsv and the edited targets' graphs (into targets/, to open in Unity); returns the table.</summary>
        private static string WriteTargets(string output, SuiteTargets.Choice choice)
        {
            string folder = Path.Combine(output, "targets");
            Directory.CreateDirectory(folder);
            var text = new StringBuilder("target\tkind\tproject\tseed\ttarget graph\tdistance\tedits\tmadeBy\teditRng\toperations\n");
            for (int i = 0; i < choice.Targets.Count; i++)
            {
                var t = choice.Targets[i];
                string graph = t.Name;
                if (t.Kind == TargetKind.Edited)
                {
                    graph = $"targets/{i + 1:D3} {t.Project} {t.Name}.shadergraph";
                    AtomicFile.WriteAllBytes(Path.Combine(output, graph), t.Graph.ToBytes());
                }
                string madeBy = t.MadeBy is SessionMode mode ? BreedingSchemes.Name(mode) : "";
                text.Append($"{i + 1}\t{t.KindName}\t{t.Project}\t{t.Seed}\t{graph}\t{F(t.Distance)}\t{t.Edits}\t{madeBy}\t{(t.Kind == TargetKind.Edited ? t.EditRng.ToString(CultureInfo.InvariantCulture) : "")}\t{string.Join(" | ", t.Operations)}\n");
            }
            foreach (var (target, reason) in choice.Dropped)
                text.Append($"dropped\tedited\t{target.Split('/')[0]}\t\t{target}\t\t\t\t\t{reason}\n");
            AtomicFile.WriteAllBytes(Path.Combine(output, "targets.tsv"), Encoding.UTF8.GetBytes(text.ToString()));
            return text.ToString();
        }

        internal static string S(double seconds) => seconds.ToString("0.0", CultureInfo.InvariantCulture);

        internal static string N(double noise) => noise.ToString(CultureInfo.InvariantCulture);

        internal static string F(double value) => value.ToString("0.000", CultureInfo.InvariantCulture);
    }
}
