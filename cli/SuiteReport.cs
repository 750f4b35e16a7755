using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;
using static Polimi.ShaderEvo.Cli.SimulateSuiteCommand;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// What <c>simulate-suite</c> reports, per noise level: per kind of target (all, edited, same-project) and mode
    /// the success within 120 and 300 user-seconds, the median user-seconds to the threshold (failures at 300) and
    /// secondary figures; when steady and baseline both ran, the paired statistics (<see cref="PairedComparison"/>:
    /// McNemar, and the baseline's user-seconds over steady's with projects resampled); the edited targets' success
    /// by who made them and how many edits; and the plots. All in summary.md, with the plots beside it.
    /// </summary>
    internal sealed class SuiteReport
    {
        /// <summary>The user-seconds the tables report success within; the last is the seconds budget.</summary>
        public static readonly IReadOnlyList<double> SecondMarks = new[] { 120.0, 300.0 };

        private static readonly double SecondsBudget = SecondMarks[SecondMarks.Count - 1];

        private readonly SuitePlan plan;
        private readonly SuiteTargets.Choice choice;
        private readonly IReadOnlyList<SuiteRun> runs;
        private readonly UserRule user;

        /// <summary>The report of <paramref name="runs"/> of <paramref name="plan"/> on <paramref name="choice"/>'s targets, by users like <paramref name="user"/>.</summary>
        public SuiteReport(SuitePlan plan, SuiteTargets.Choice choice, IReadOnlyList<SuiteRun> runs, UserRule user)
        {
            this.plan = plan;
            this.choice = choice;
            this.runs = runs;
            this.user = user;
        }

        /// <summary>Writes summary.md and the plots into the plan's output folder; <paramref name="elapsed"/> is the whole suite's time.</summary>
        public void Write(TimeSpan elapsed)
        {
            var text = new StringBuilder("# Thumbs to target: the suite\n\n");
            text.Append(Targets()).Append('\n');
            text.Append($"Sessions: {plan.Runs} random-generator seed{(plan.Runs == 1 ? "" : "s")} per target, mode and noise level; population {plan.Population}, {plan.Offspring} offspring per steady-state step, "
                + $"budget {plan.Budget} actions (and {plan.Budget} steps); reached at {F(plan.Threshold)} × the seed's distance to the target.\n");
            text.Append($"The user: noise {string.Join(" and ", plan.Noises.Select(N))} (Bradley–Terry temperature; its generator seeded with each run's seed); {user.Time}.\n");
            var options = new SteadyOptions();
            plan.Steady(options);
            if (options.JitterConstants) text.Append("Steady-state mutations include the jitter of every unlocked constant at once.\n");
            if (user.RefineWithin > 0) text.Append($"The user refines a first-ranked tile within {F(user.RefineWithin)} × the seed's distance of the target.\n");
            if (options.Screen is int k) text.Append($"Steady-state steps pre-screened from {k} candidates per offspring by the preference model.\n");
            if (user.LikeMargin != null || options.Replacement != ReplacementRule.Random)
                text.Append($"\"More like this\" {(user.LikeMargin is double m ? $"when the first tile beats the second by {F(m)}, {(options.LikeOffspring is int n ? n.ToString(CultureInfo.InvariantCulture) : "population - 2")} offspring" : "never")}; steady-state replacement {ReplacementRules.Name(options.Replacement)}.\n");
            foreach (double noise in plan.Noises)
            {
                var mine = runs.Where(r => r.Noise == noise).ToList();
                text.Append($"\n## Noise {N(noise)}\n\n");
                text.Append(Table(mine));
                if (plan.Modes.Contains(SessionMode.Steady) && plan.Modes.Contains(SessionMode.Baseline)) text.Append('\n').Append(Paired(mine));
                if (mine.Any(r => r.Target.Kind == TargetKind.Edited)) text.Append('\n').Append(ByMaker(mine));
                string success = $"success-noise-{N(noise)}.svg", distance = $"distance-noise-{N(noise)}.svg";
                text.Append($"\n![Sessions reaching the target within t user-seconds, noise {N(noise)}]({success})\n");
                AtomicFile.WriteAllBytes(Path.Combine(plan.Output, success), Encoding.UTF8.GetBytes(SimulateSuccessPlot.Svg(
                    $"Sessions reaching the target within t user-seconds, {choice.Targets.Count} targets × {plan.Runs} seeds, noise {N(noise)}",
                    plan.Modes.Select(m => (BreedingSchemes.Name(m), (IReadOnlyList<double>)mine.Where(r => r.Mode == m && r.Result.Reached).Select(r => r.Result.UserSeconds).ToList(), mine.Count(r => r.Mode == m))).ToList(),
                    SecondsBudget, SecondMarks)));
                AtomicFile.WriteAllBytes(Path.Combine(plan.Output, distance), Encoding.UTF8.GetBytes(DistancePlot.Svg(
                    $"Best distance to the target (× the seed's) against actions, {choice.Targets.Count} targets × {plan.Runs} seeds, noise {N(noise)}",
                    plan.Modes.Select(m => Curves(BreedingSchemes.Name(m), mine.Where(r => r.Mode == m).ToList())).ToList(), plan.Budget, plan.Threshold)));
            }
            text.Append($"\nWhole suite: {elapsed.TotalMinutes:0.0} minutes with {plan.Jobs} job{(plan.Jobs == 1 ? "" : "s")}.\n");
            AtomicFile.WriteAllBytes(Path.Combine(plan.Output, "summary.md"), Encoding.UTF8.GetBytes(text.ToString()));
        }

        private string Targets()
        {
            var same = choice.Targets.Where(t => t.Kind == TargetKind.SameProject).ToList();
            var edited = choice.Targets.Where(t => t.Kind == TargetKind.Edited).ToList();
            string Projects(IEnumerable<SuiteTarget> targets) => targets.Select(t => t.Project).Distinct().Count().ToString(CultureInfo.InvariantCulture);
            var text = new StringBuilder($"{choice.Targets.Count} targets from {Projects(choice.Targets)} projects (targets.tsv): {same.Count} same-project pairs from {Projects(same)} projects, "
                + $"{edited.Count} edited targets from {Projects(edited)} projects");
            if (edited.Count > 0)
                text.Append($" ({string.Join(", ", SuiteTargets.EditCounts.Select(e => $"{edited.Count(t => t.Edits == e)} of {e} edits"))}; "
                    + $"{edited.Count(t => t.MadeBy == SessionMode.Steady)} made by steady's operators, {edited.Count(t => t.MadeBy == SessionMode.Baseline)} by the baseline's; "
                    + $"distance to the seed {F(edited.Min(t => t.Distance))} to {F(edited.Max(t => t.Distance))}, median {F(PairedComparison.Quantile(edited.Select(t => t.Distance).ToList(), 0.5))})");
            text.Append(".\n");
            if (choice.Dropped.Count > 0)
            {
                text.Append($"{choice.Dropped.Count} edited target{(choice.Dropped.Count == 1 ? " was" : "s were")} dropped: ");
                text.Append(string.Join("; ", choice.Dropped.GroupBy(d => Reason(d.Reason)).OrderBy(g => g.Key, StringComparer.Ordinal).Select(g => $"{g.Count()} {g.Key}")));
                text.Append(".\n");
            }
            return text.ToString();
        }

        /// <summary>A drop's reason without its figures, to count alike ones together.</summary>
        private static string Reason(string reason)
        {
            int cut = reason.IndexOfAny(new[] { '(', ':' });
            return (cut < 0 ? reason : reason.Substring(0, cut)).Trim();
        }

        private IEnumerable<(string Name, List<SuiteRun> Runs)> Kinds(List<SuiteRun> runs)
        {
            yield return ("all", runs);
            foreach (var kind in new[] { TargetKind.Edited, TargetKind.SameProject })
                if (runs.Any(r => r.Target.Kind == kind)) yield return (SuiteTarget.KindNames(kind), runs.Where(r => r.Target.Kind == kind).ToList());
        }

        private string Table(List<SuiteRun> runs)
        {
            var text = new StringBuilder($"| targets | mode | success within {SecondMarks[0]:0} user-s | within {SecondsBudget:0} user-s | median user-seconds to the threshold (failures at {SecondsBudget:0}) | quartiles "
                + "| of them on the first screen | success (action budget) | median actions (failures at the budget) | median new tiles seen | median steps | median best distance (× the seed's) |\n");
            text.Append("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
            foreach (var (kind, ofKind) in Kinds(runs))
                foreach (var mode in plan.Modes)
                {
                    var mine = ofKind.Where(r => r.Mode == mode).ToList();
                    var toThreshold = mine.Select(r => ToThreshold(r)).ToList();
                    var actions = mine.Select(r => (double)(r.Result.Reached ? r.Result.Actions : plan.Budget)).ToList();
                    string Within(double limit) => Share(mine.Count(r => r.Result.Reached && r.Result.UserSeconds <= limit), mine.Count);
                    // Reached before any step: a seed variant of the first population was already close enough.
                    int first = mine.Count(r => r.Result.Reached && r.Result.UserSeconds <= SecondsBudget && r.Result.Steps == 0);
                    text.Append($"| {kind} | {BreedingSchemes.Name(mode)} | {Within(SecondMarks[0])} | {Within(SecondsBudget)} | {Q(toThreshold, 0.5)} | {Q(toThreshold, 0.25)}–{Q(toThreshold, 0.75)} "
                        + $"| {first} | {Share(mine.Count(r => r.Result.Reached), mine.Count)} | {Q(actions, 0.5)} | {Q(mine.Select(r => (double)r.Result.TilesSeen).ToList(), 0.5)} "
                        + $"| {Q(mine.Select(r => (double)r.Result.Steps).ToList(), 0.5)} | {F(PairedComparison.Quantile(mine.Select(r => r.Result.BestDistance / r.Target.Distance).ToList(), 0.5))} |\n");
                }
            return text.ToString();
        }

        private string Paired(List<SuiteRun> runs)
        {
            var text = new StringBuilder($"Steady against the baseline, sessions paired by target and random-generator seed; success within {SecondsBudget:0} user-seconds; "
                + $"ratios of the baseline's user-seconds to the threshold over steady's (above 1: steady needs fewer; failures at {SecondsBudget:0}), "
                + $"with 95% bootstrap intervals resampling projects ({PairedComparison.DefaultResamples} resamples):\n\n");
            text.Append("| targets | pairs | projects | both reached | only steady | only baseline | neither | McNemar p | median ratio | 95% interval | mean ratio | 95% interval |\n");
            text.Append("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
            foreach (var (kind, ofKind) in Kinds(runs))
            {
                var baseline = ofKind.Where(r => r.Mode == SessionMode.Baseline).ToDictionary(r => (r.Number, r.Rng));
                var pairs = ofKind.Where(r => r.Mode == SessionMode.Steady && baseline.ContainsKey((r.Number, r.Rng)))
                    .Select(r => (Steady: r, Baseline: baseline[(r.Number, r.Rng)]))
                    .Select(p => new SessionPair(p.Steady.Target.Project, p.Steady.Result.Reached, p.Steady.Result.UserSeconds, p.Baseline.Result.Reached, p.Baseline.Result.UserSeconds)).ToList();
                if (pairs.Count == 0) continue;
                var c = new PairedComparison(pairs, SecondsBudget);
                text.Append($"| {kind} | {c.Pairs} | {c.Projects} | {c.Both} | {c.OnlyCandidate} | {c.OnlyReference} | {c.Neither} | {P(c.McNemarP)} "
                    + $"| {R(c.MedianRatio)} | {R(c.MedianRatioInterval.Low)}–{R(c.MedianRatioInterval.High)} | {R(c.MeanRatio)} | {R(c.MeanRatioInterval.Low)}–{R(c.MeanRatioInterval.High)} |\n");
            }
            return text.ToString();
        }

        private string ByMaker(List<SuiteRun> runs)
        {
            var text = new StringBuilder($"Edited targets by whose operators made them and how many edits (success within {SecondsBudget:0} user-seconds):\n\n");
            text.Append("| made by | edits | targets | " + string.Join(" | ", plan.Modes.Select(BreedingSchemes.Name)) + " |\n");
            text.Append("|---|---|---|" + string.Concat(plan.Modes.Select(_ => "---|")) + "\n");
            foreach (var maker in new[] { SessionMode.Steady, SessionMode.Baseline })
                foreach (int edits in SuiteTargets.EditCounts)
                {
                    var mine = runs.Where(r => r.Target.MadeBy == maker && r.Target.Edits == edits).ToList();
                    if (mine.Count == 0) continue;
                    text.Append($"| {BreedingSchemes.Name(maker)} | {edits} | {mine.Select(r => r.Number).Distinct().Count()} | "
                        + string.Join(" | ", plan.Modes.Select(m => mine.Where(r => r.Mode == m).ToList()).Select(s => Share(s.Count(r => r.Result.Reached && r.Result.UserSeconds <= SecondsBudget), s.Count))) + " |\n");
                }
            return text.ToString();
        }

        private static double ToThreshold(SuiteRun r) => r.Result.Reached ? Math.Min(r.Result.UserSeconds, SecondsBudget) : SecondsBudget;

        private (string, double[], double[], double[]) Curves(string name, List<SuiteRun> runs)
        {
            var curves = runs.Select(r => Curve(r.Result, plan.Budget, r.Target.Distance)).ToList();
            double[] At(double q) => Enumerable.Range(0, plan.Budget + 1).Select(a => PairedComparison.Quantile(curves.Select(c => c[a]).ToList(), q)).ToArray();
            return (name, At(0.25), At(0.5), At(0.75));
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

        private static string Q(List<double> values, double q) => PairedComparison.Quantile(values, q).ToString("0.#", CultureInfo.InvariantCulture);

        /// <summary>A count out of a total and its percentage, as the tables print them.</summary>
        internal static string Share(int count, int of) => of == 0 ? "–" : $"{count}/{of} ({100.0 * count / of:0}%)";

        /// <summary>A ratio, as the tables print it.</summary>
        internal static string R(double ratio) => ratio.ToString("0.00", CultureInfo.InvariantCulture);

        /// <summary>A p-value, as the tables print it.</summary>
        internal static string P(double p) => p < 0.001 ? p.ToString("0.0e0", CultureInfo.InvariantCulture) : p.ToString("0.000", CultureInfo.InvariantCulture);
    }
}
