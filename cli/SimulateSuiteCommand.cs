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
    /// <c>shaderevo simulate-suite --corpus DIR --out DIR</c>: the benchmark of thumbs to target. The
    /// corpus pairs (<see cref="SuitePairs"/>), each run with several random-generator seeds per mode;
    /// per mode the success within 120 and 300 user-seconds (<see cref="UserTime"/>), the median user-seconds
    /// to the threshold (failures at the seconds budget), actions and tiles seen, a table (summary.md),
    /// every run (runs.tsv), a plot of success against user-seconds (success.svg) and one of the best
    /// distance against the actions (distance.svg). <c>--quick</c> is a subset for a check in minutes.
    /// </summary>
    internal static class SimulateSuiteCommand
    {
        /// <summary>
        /// The suite's success threshold, per pair: this fraction of the distance between the seed's preview and
        /// the target's. The corpus pairs lie 0.2 to 0.7 apart, so one absolute threshold would make some trivial
        /// and others impossible; the fraction was chosen from calibration runs (docs/thumbs-to-target.md).
        /// </summary>
        public const double RelativeThreshold = 0.5;

        /// <summary>The user-seconds the table reports success within; the last is the seconds budget.</summary>
        public static readonly IReadOnlyList<double> SecondMarks = new[] { 120.0, 300.0 };

        /// <summary>What <c>--quick</c> runs: this many pairs, this many seeds per pair and mode.</summary>
        public const int QuickPairs = 3, QuickRuns = 2;

        public static Command Create()
        {
            var corpus = new Option<string>("--corpus") { Description = "The corpus folder (MANIFEST.tsv and files/)", DefaultValueFactory = _ => "../shared/corpus" };
            var output = new Option<string>("--out") { Description = "Folder for the results (created if missing; its summary.md, runs.tsv, pairs.tsv and distance.svg are replaced)", Required = true };
            var pairs = new Option<int>("--pairs") { Description = "Target and seed pairs", DefaultValueFactory = _ => 20 };
            var runs = new Option<int>("--runs") { Description = "Random-generator seeds per pair and mode (1..N)", DefaultValueFactory = _ => 5 };
            var budget = new Option<int>("--budget") { Description = "Actions per session (also its step limit)", DefaultValueFactory = _ => 40 };
            var population = new Option<int>("--population") { Description = "Population size", DefaultValueFactory = _ => 10 };
            var threshold = new Option<double>("--threshold") { Description = "Success: a preview within this fraction of the seed's own distance to the target", DefaultValueFactory = _ => RelativeThreshold };
            var jobs = new Option<int>("--jobs") { Description = "Sessions run at once", DefaultValueFactory = _ => 1 };
            var pairsOnly = new Option<bool>("--pairs-only") { Description = "Only choose and print the pairs" };
            var modes = new Option<string>("--modes") { Description = "The modes to run, comma-separated", DefaultValueFactory = _ => "steady,baseline" };
            var offspring = new Option<int>("--offspring") { Description = "Offspring per steady-state step (ShaderEvo's default: 2)", DefaultValueFactory = _ => 2 };
            var quick = new Option<bool>("--quick") { Description = $"A quick subset: the first {QuickPairs} pairs, {QuickRuns} seeds each (overrides --pairs and --runs)" };
            var user = new SimulateUserOptions();
            var command = new Command("simulate-suite", "Benchmark: simulated users reach corpus targets from seeds of the same project, in steady and baseline mode; writes a table and plots of success against user-seconds and of distance against actions.")
            {
                corpus, output, pairs, runs, budget, population, threshold, jobs, pairsOnly, modes, offspring, quick,
            };
            foreach (var option in user.All) command.Options.Add(option);
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                bool isQuick = result.GetValue(quick);
                return Run(result.GetValue(corpus)!, result.GetValue(output)!, isQuick ? QuickPairs : result.GetValue(pairs), isQuick ? QuickRuns : result.GetValue(runs),
                    result.GetValue(budget), result.GetValue(population), result.GetValue(threshold), result.GetValue(jobs), result.GetValue(pairsOnly), result.GetValue(modes)!, result.GetValue(offspring),
                    rng =>
                    {
                        var rule = new UserRule();
                        user.Apply(result, rule, rng);
                        return rule;
                    });
            }));
            return command;
        }

        private sealed class Row
        {
            public Row(int pair, SessionMode mode, int rng, SimulationResult result, double seconds)
            {
                Pair = pair;
                Mode = mode;
                Rng = rng;
                Result = result;
                Seconds = seconds;
            }

            public int Pair { get; }
            public SessionMode Mode { get; }
            public int Rng { get; }
            public SimulationResult Result { get; }
            public double Seconds { get; }
        }

        /// <summary>Runs the suite; <paramref name="userFor"/> gives a run's user (its noise and time) for its random-generator seed.</summary>
        private static int Run(string corpus, string output, int pairCount, int runs, int budget, int population, double threshold, int jobs, bool pairsOnly, string modeList, int offspring,
            Func<int, UserRule> userFor)
        {
            if (pairCount < 1 || runs < 1 || budget < 1 || jobs < 1) throw new ArgumentException("--pairs, --runs, --budget and --jobs must be at least 1");
            var modes = modeList.Split(',').Select(m => m.Trim()).Select(m => BreedingSchemes.FromName(m)
                ?? throw new ArgumentException($"--modes {modeList}: expected steady, baseline or both, comma-separated")).Distinct().ToList();
            var clock = Stopwatch.StartNew();
            var pairs = SuitePairs.Choose(corpus, pairCount);
            Directory.CreateDirectory(output);
            var pairText = new StringBuilder("pair\tproject\tseed\ttarget\tdistance\n");
            for (int i = 0; i < pairs.Count; i++)
                pairText.Append($"{i + 1}\t{pairs[i].Project}\t{pairs[i].Seed}\t{pairs[i].Target}\t{F(pairs[i].Distance)}\n");
            AtomicFile.WriteAllBytes(Path.Combine(output, "pairs.tsv"), Encoding.UTF8.GetBytes(pairText.ToString()));
            Console.WriteLine($"{pairs.Count} pairs chosen in {clock.Elapsed.TotalSeconds:0} s ({Path.Combine(output, "pairs.tsv")})");
            if (pairsOnly)
            {
                Console.Write(pairText);
                return 0;
            }
            if (!(threshold > 0 && threshold < 1)) throw new ArgumentException($"--threshold {threshold}: expected a fraction between 0 and 1");
            var sample = userFor(1);
            if (sample.Problems() is var problems && problems.Count > 0) throw new ArgumentException("bad simulated user: " + string.Join("; ", problems));
            var library = Simulations.SampleLibrary();
            string files = Path.Combine(corpus, "files");
            var work = (from i in Enumerable.Range(0, pairs.Count) from mode in modes from rng in Enumerable.Range(1, runs) select (i, mode, rng)).ToList();
            var rows = new Row?[work.Count];
            int done = 0;
            Parallel.For(0, work.Count, new ParallelOptions { MaxDegreeOfParallelism = jobs }, k =>
            {
                var (i, mode, rng) = work[k];
                var watch = Stopwatch.StartNew();
                // The user saves what has come halfway from the threshold to the seed's distance, and stops at the threshold.
                var rule = userFor(rng);
                rule.Budget = rule.MaxSteps = budget;
                rule.Threshold = threshold * pairs[i].Distance;
                rule.SaveDistance = (1 + threshold) / 2 * pairs[i].Distance;
                // As the threshold, the refine distance is a fraction of the seed's own distance here.
                rule.RefineWithin = Math.Min(1, rule.RefineWithin * pairs[i].Distance);
                var run = Simulations.Run(Path.Combine(files, pairs[i].Target), new[] { Path.Combine(files, pairs[i].Seed) }, library, mode, null, population, rng, rule, offspring);
                rows[k] = new Row(i + 1, mode, rng, run, watch.Elapsed.TotalSeconds);
                int finished = System.Threading.Interlocked.Increment(ref done);
                lock (rows)
                    Console.WriteLine($"[{finished}/{work.Count}] pair {i + 1} {Name(mode)} rng {rng}: {(run.Reached ? "reached" : "not reached")} in {run.Actions} actions, {run.TilesSeen} tiles seen, {S(run.UserSeconds)} user-seconds, {run.Steps} steps, best {F(run.BestDistance)} ({watch.Elapsed.TotalSeconds:0.0} s)");
            });
            var all = rows.Select(r => r!).ToList();
            var runText = new StringBuilder("pair\tmode\trng\treached\tactions\tsteps\ttiles\tuserSeconds\tbest\tseconds\tstop\n");
            foreach (var r in all)
                runText.Append($"{r.Pair}\t{Name(r.Mode)}\t{r.Rng}\t{(r.Result.Reached ? 1 : 0)}\t{r.Result.Actions}\t{r.Result.Steps}\t{r.Result.TilesSeen}\t{S(r.Result.UserSeconds)}\t{F(r.Result.BestDistance)}\t{r.Seconds.ToString("0.0", CultureInfo.InvariantCulture)}\t{r.Result.Stop}\n");
            AtomicFile.WriteAllBytes(Path.Combine(output, "runs.tsv"), Encoding.UTF8.GetBytes(runText.ToString()));

            double secondsBudget = SecondMarks[SecondMarks.Count - 1];
            var summary = new StringBuilder();
            summary.Append($"{pairs.Count} pairs × {runs} seeds per mode; population {population}, {offspring} offspring per steady-state step, budget {budget} actions (and {budget} steps); reached at {F(threshold)} × the seed's distance to the target.\n");
            summary.Append($"The user: noise {sample.Noise.ToString(CultureInfo.InvariantCulture)} (Bradley–Terry temperature; its generator seeded with each run's seed); {sample.Time}.\n\n");
            summary.Append($"| mode | success within {SecondMarks[0]:0} user-s | within {secondsBudget:0} user-s | median user-seconds to the threshold (failures at {secondsBudget:0}) | quartiles | success (action budget) | median actions (failures at the budget) | median new tiles seen | median steps | median best distance (× the seed's) | median seconds per session |\n");
            summary.Append("|---|---|---|---|---|---|---|---|---|---|---|\n");
            var series = new List<(string, double[], double[], double[])>();
            var successes = new List<(string, IReadOnlyList<double>, int)>();
            foreach (var mode in modes)
            {
                var mine = all.Where(r => r.Mode == mode).ToList();
                var actions = mine.Select(r => (double)(r.Result.Reached ? r.Result.Actions : budget)).ToList();
                var toThreshold = mine.Select(r => r.Result.Reached ? Math.Min(r.Result.UserSeconds, secondsBudget) : secondsBudget).ToList();
                string Within(double limit) => Share(mine.Count(r => r.Result.Reached && r.Result.UserSeconds <= limit), mine.Count);
                summary.Append($"| {Name(mode)} | {Within(SecondMarks[0])} | {Within(secondsBudget)} | {Quantile(toThreshold, 0.5):0.#} | {Quantile(toThreshold, 0.25):0.#}–{Quantile(toThreshold, 0.75):0.#} "
                    + $"| {Share(mine.Count(r => r.Result.Reached), mine.Count)} | {Quantile(actions, 0.5):0.#} | {Quantile(mine.Select(r => (double)r.Result.TilesSeen).ToList(), 0.5):0.#} "
                    + $"| {Quantile(mine.Select(r => (double)r.Result.Steps).ToList(), 0.5):0.#} | {F(Quantile(mine.Select(r => r.Result.BestDistance / pairs[r.Pair - 1].Distance).ToList(), 0.5))} | {Quantile(mine.Select(r => r.Seconds).ToList(), 0.5):0.0} |\n");
                successes.Add((Name(mode), mine.Where(r => r.Result.Reached).Select(r => r.Result.UserSeconds).ToList(), mine.Count));
                var curves = mine.Select(r => Curve(r.Result, budget, pairs[r.Pair - 1].Distance)).ToList();
                double[] At(double q) => Enumerable.Range(0, budget + 1).Select(a => Quantile(curves.Select(c => c[a]).ToList(), q)).ToArray();
                series.Add((Name(mode), At(0.25), At(0.5), At(0.75)));
            }
            summary.Append($"\nWhole suite: {clock.Elapsed.TotalMinutes:0.0} minutes with {jobs} job{(jobs == 1 ? "" : "s")}.\n");
            AtomicFile.WriteAllBytes(Path.Combine(output, "summary.md"), Encoding.UTF8.GetBytes(summary.ToString()));
            AtomicFile.WriteAllBytes(Path.Combine(output, "distance.svg"), Encoding.UTF8.GetBytes(
                DistancePlot.Svg($"Best distance to the target (× the seed's) against actions, {pairs.Count} pairs × {runs} seeds", series, budget, threshold)));
            AtomicFile.WriteAllBytes(Path.Combine(output, "success.svg"), Encoding.UTF8.GetBytes(
                SimulateSuccessPlot.Svg($"Sessions reaching the target within t user-seconds, {pairs.Count} pairs × {runs} seeds, noise {sample.Noise.ToString(CultureInfo.InvariantCulture)}", successes, secondsBudget, SecondMarks)));
            Console.Write(summary);
            return 0;
        }

        /// <summary>The best distance seen after spending at most a actions, for a = 0..budget (held after the session ends), as a fraction of the seed's (<paramref name="start"/>).</summary>
        private static double[] Curve(SimulationResult result, int budget, double start)
        {
            var curve = new double[budget + 1];
            double best = double.PositiveInfinity;
            int screen = 0;
            for (int a = 0; a <= budget; a++)
            {
                // A screen is seen once the actions before it are spent.
                while (screen < result.Screens.Count && result.Screens[screen].TotalActions - result.Screens[screen].Actions <= a)
                    best = Math.Min(best, result.Screens[screen++].Best);
                curve[a] = best / start;
            }
            return curve;
        }

        /// <summary>The q-quantile, interpolated between order statistics.</summary>
        private static double Quantile(List<double> values, double q)
        {
            if (values.Count == 0) return double.NaN;
            var sorted = values.OrderBy(v => v).ToList();
            double position = q * (sorted.Count - 1);
            int below = (int)Math.Floor(position);
            int above = Math.Min(sorted.Count - 1, below + 1);
            return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
        }

        private static string Share(int count, int of) => $"{count}/{of} ({100.0 * count / of:0}%)";

        private static string S(double seconds) => seconds.ToString("0.0", CultureInfo.InvariantCulture);

        private static string Name(SessionMode mode) => mode.ToString().ToLowerInvariant();

        private static string F(double value) => value.ToString("0.000", CultureInfo.InvariantCulture);
    }
}
