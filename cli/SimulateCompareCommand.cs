using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo simulate-compare BASE NAME=RUNS...</c>: the ablation table of docs/thumbs-to-target.md. Each RUNS is
    /// the runs.tsv of a steady-only <c>simulate-suite</c> with one setting changed; BASE a full suite's (both modes). Every
    /// steady session is paired by target and seed with BASE's steady session (success, exact McNemar) and with its
    /// baseline session (<see cref="PairedComparison"/>: the ratios of user-seconds, with intervals resampling projects).
    /// </summary>
    internal static class SimulateCompareCommand
    {
        public static Command Create()
        {
            var baseRuns = new Argument<string>("BASE") { Description = "The runs.tsv of a full simulate-suite run (steady and baseline sessions)" };
            var named = new Argument<string[]>("NAME=RUNS") { Description = "Steady-only runs.tsv files to compare, each named as its row (split at the last =)", Arity = ArgumentArity.ZeroOrMore };
            var noise = new Option<double>("--noise") { Description = "The noise level compared", DefaultValueFactory = _ => 0.03 };
            var command = new Command("simulate-compare", "Compares steady-only simulate-suite runs, each with a setting changed, with a full run: success and user-seconds, paired with its steady sessions (McNemar) and its baseline sessions (ratios, projects resampled).")
            {
                baseRuns, named, noise,
            };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                Console.Write(Table(result.GetValue(baseRuns)!, result.GetValue(named)!, result.GetValue(noise)));
                return 0;
            }));
            return command;
        }

        /// <summary>The table: BASE's steady sessions as "defaults", then each named run.</summary>
        internal static string Table(string basePath, IReadOnlyList<string> named, double noise)
        {
            var all = SuiteRunsFile.Read(basePath).Where(r => r.Noise == noise).ToList();
            var steady = all.Where(r => r.Mode == SessionMode.Steady).ToDictionary(r => r.Key);
            var baseline = all.Where(r => r.Mode == SessionMode.Baseline).ToDictionary(r => r.Key);
            if (steady.Count == 0 || baseline.Count == 0)
                throw new EvolutionException($"{basePath}: expected steady and baseline sessions at noise {N(noise)}, found {steady.Count} and {baseline.Count}");
            var runs = new List<(string Name, IReadOnlyList<SuiteRunsFile.Row> Rows)> { ("defaults", steady.Values.ToList()) };
            foreach (var argument in named)
            {
                int equals = argument.LastIndexOf('='); // a name may hold one ("K = 8")
                if (equals < 1) throw new EvolutionException($"{argument}: expected NAME=RUNS (a row's name, then a runs.tsv)");
                string path = argument.Substring(equals + 1);
                var rows = SuiteRunsFile.Read(path).Where(r => r.Noise == noise && r.Mode == SessionMode.Steady).ToList();
                if (rows.Count == 0) throw new EvolutionException($"{path}: expected steady sessions at noise {N(noise)}, found none");
                if (rows.FirstOrDefault(r => !steady.ContainsKey(r.Key) || !baseline.ContainsKey(r.Key)) is SuiteRunsFile.Row odd)
                    throw new EvolutionException($"{path}: target {odd.Target}, rng {odd.Rng} has no steady and baseline session in {basePath} to pair with: compare runs of the same suite");
                runs.Add((argument.Substring(0, equals), rows));
            }
            double budget = SuiteReport.SecondMarks[SuiteReport.SecondMarks.Count - 1];
            bool Within(SuiteRunsFile.Row r, double seconds) => r.Reached && r.UserSeconds <= seconds;
            var text = new StringBuilder($"Steady-state sessions at noise {N(noise)}, each paired by target and seed with {basePath}'s steady session (McNemar on success within {budget:0} user-seconds) "
                + $"and baseline session (the baseline's user-seconds over this one's, failures at {budget:0}; 95% intervals from {PairedComparison.DefaultResamples} resamples of projects):\n\n");
            text.Append("| steady with | " + string.Join(" | ", SuiteReport.SecondMarks.Select(s => $"within {s:0} user-s")) + " | of them on the first screen | median user-s | mean user-s "
                + "| against the defaults: only this / only them, McNemar p | baseline ÷ this: median (95%) | mean (95%) |\n");
            text.Append("|---|" + string.Concat(SuiteReport.SecondMarks.Select(_ => "---|")) + "---|---|---|---|---|---|\n");
            for (int i = 0; i < runs.Count; i++)
            {
                var (name, rows) = runs[i];
                int n = rows.Count;
                var seconds = rows.Select(r => Within(r, budget) ? r.UserSeconds : budget).ToList();
                int onlyThis = rows.Count(r => Within(r, budget) && !Within(steady[r.Key], budget));
                int onlyThem = rows.Count(r => !Within(r, budget) && Within(steady[r.Key], budget));
                var against = new PairedComparison(rows.Select(r => new SessionPair(r.Project, r.Reached, r.UserSeconds, baseline[r.Key].Reached, baseline[r.Key].UserSeconds)).ToList(), budget);
                text.Append($"| {name} | " + string.Join(" | ", SuiteReport.SecondMarks.Select(s => SuiteReport.Share(rows.Count(r => Within(r, s)), n)))
                    + $" | {rows.Count(r => Within(r, budget) && r.Steps == 0)} | {F(PairedComparison.Quantile(seconds, 0.5))} | {F(seconds.Average())} "
                    + $"| {(i == 0 ? "–" : $"{onlyThis} / {onlyThem}, p = {SuiteReport.P(PairedComparison.ExactMcNemar(onlyThis, onlyThem))}")} "
                    + $"| {SuiteReport.R(against.MedianRatio)} ({SuiteReport.R(against.MedianRatioInterval.Low)}–{SuiteReport.R(against.MedianRatioInterval.High)}) "
                    + $"| {SuiteReport.R(against.MeanRatio)} ({SuiteReport.R(against.MeanRatioInterval.Low)}–{SuiteReport.R(against.MeanRatioInterval.High)}) |\n");
            }
            return text.ToString();
        }

        private static string N(double value) => value.ToString("0.###", CultureInfo.InvariantCulture);

        private static string F(double value) => value.ToString("0.0", CultureInfo.InvariantCulture);
    }
}
