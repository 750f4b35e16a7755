using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo simulate --target FILE --seed FILE... [--mode steady|baseline] [--budget N] [--population N] [--rng S] [--noise T] [--json]</c>:
    /// a simulated user (<see cref="SimulatedUser"/>) runs a session towards a target graph; its modelled
    /// user-seconds (<see cref="UserTime"/>) are printed with the constants they were counted with.
    /// </summary>
    internal static class SimulateCommand
    {
        public static Command Create()
        {
            var target = new Option<string>("--target") { Description = "The graph the simulated user has in mind", Required = true };
            var seeds = new Option<string[]>("--seed") { Description = "Seed graphs to start from", Required = true, AllowMultipleArgumentsPerToken = true };
            var mode = new Option<string>("--mode") { Description = "steady (ShaderEvo) or baseline (the original tool's algorithm)", DefaultValueFactory = _ => "steady" };
            mode.AcceptOnlyFromAmong("steady", "baseline");
            var budget = new Option<int>("--budget") { Description = "Actions the user may spend (thumbs, parents, saves)", DefaultValueFactory = _ => new UserRule().Budget };
            var steps = new Option<int?>("--max-steps") { Description = "Steps the user may take (default: the budget)" };
            var population = new Option<int>("--population") { Description = "Population size (tiles on the screen)", DefaultValueFactory = _ => 10 };
            var rng = EvolveOptions.Rng();
            var threshold = new Option<double>("--threshold") { Description = "Reached when a preview is this close to the target's (perceptual distance, 0..1)", DefaultValueFactory = _ => new UserRule().Threshold };
            var strength = new Option<string?>("--strength") { Description = "low, medium or high (default: medium for steady, low for baseline)" };
            strength.AcceptOnlyFromAmong("low", "medium", "high");
            var library = new Option<string[]>("--library") { Description = "Graphs the baseline grafts from, besides the seeds (default: the package's sample seeds)", AllowMultipleArgumentsPerToken = true };
            var output = new Option<string>("--out") { Description = "Folder to write the best individual's graph into (created if missing; nothing is overwritten)", DefaultValueFactory = _ => "." };
            var json = new Option<bool>("--json") { Description = "Print the run as JSON" };
            var screen = new Option<string>("--screen") { Description = "Steady-state steps pre-screened: K candidates per offspring, or off (default)", DefaultValueFactory = _ => "off" };
            var user = new SimulateUserOptions();
            var command = new Command("simulate", "Run a simulated user through a session towards a target: it votes on the tiles closest to and farthest from the target's preview, sometimes picks the two closest as parents, saves close ones, and stops at the threshold or when its budget is spent.")
            {
                target, seeds, mode, budget, steps, population, rng, threshold, strength, library, output, json, screen,
            };
            foreach (var option in user.All) command.Options.Add(option);
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var rule = new UserRule { Budget = result.GetValue(budget), Threshold = result.GetValue(threshold) };
                rule.MaxSteps = result.GetValue(steps) ?? rule.Budget;
                rule.SaveDistance = Math.Max(rule.SaveDistance, rule.Threshold);
                user.Apply(result, rule, result.GetValue(rng));
                var chosen = BreedingSchemes.FromName(result.GetValue(mode)!) ?? SessionMode.Steady;
                var strengthValue = result.GetValue(strength) is string s ? EvolveOptions.Strength(s) : (Core.Operators.MutationStrength?)null;
                var libraryPaths = result.GetValue(library) is string[] given && given.Length > 0 ? given : Simulations.SampleLibrary().ToArray();
                var run = Simulations.Run(result.GetValue(target)!, result.GetValue(seeds)!, libraryPaths, chosen, strengthValue, result.GetValue(population), result.GetValue(rng), rule,
                    screen: SessionOptions.ParseScreen(result.GetValue(screen)!));
                string file = Simulations.WriteNew(run.Best, result.GetValue(output)!, $"Simulated {chosen.ToString().ToLowerInvariant()} {run.BestId:D4}");
                if (result.GetValue(json))
                {
                    Console.WriteLine(PlainJson.Print(new JObject
                    {
                        ["mode"] = chosen.ToString().ToLowerInvariant(),
                        ["reached"] = run.Reached,
                        ["stop"] = run.Stop,
                        ["actions"] = run.Actions,
                        ["tilesSeen"] = run.TilesSeen,
                        ["userSeconds"] = Math.Round(run.UserSeconds, 2),
                        ["steps"] = run.Steps,
                        ["best"] = file,
                        ["bestId"] = run.BestId,
                        ["bestDistance"] = Math.Round(run.BestDistance, 6),
                        ["noise"] = rule.Noise,
                        ["noiseRng"] = rule.NoiseSeed,
                        ["userTime"] = SimulateUserOptions.Json(rule.Time),
                        ["screens"] = new JArray(run.Screens.Select(x => new JObject
                        {
                            ["step"] = x.Step, ["actions"] = x.Actions, ["totalActions"] = x.TotalActions, ["newTiles"] = x.NewTiles,
                            ["userSeconds"] = Math.Round(x.Seconds, 2), ["totalUserSeconds"] = Math.Round(x.TotalSeconds, 2),
                            ["best"] = Math.Round(x.Best, 6), ["closestOnScreen"] = Math.Round(x.ClosestOnScreen, 6),
                        })),
                    }));
                    return 0;
                }
                foreach (var x in run.Screens)
                    Console.WriteLine($"step {x.Step}: {x.Actions} action{(x.Actions == 1 ? "" : "s")} (total {x.TotalActions}), {x.NewTiles} new tile{(x.NewTiles == 1 ? "" : "s")}, {S(x.Seconds)} user-seconds (total {S(x.TotalSeconds)}), best {F(x.Best)}, closest on screen {F(x.ClosestOnScreen)}");
                Console.WriteLine($"{(run.Reached ? "reached" : "not reached")}: {run.Stop}");
                Console.WriteLine($"actions {run.Actions}, tiles seen {run.TilesSeen}, user-seconds {S(run.UserSeconds)}, steps {run.Steps}, best distance {F(run.BestDistance)}");
                Console.WriteLine($"noise {rule.Noise.ToString(CultureInfo.InvariantCulture)} (its generator seeded {rule.NoiseSeed}); {rule.Time}");
                Console.WriteLine($"best #{run.BestId}: {file}");
                return 0;
            }));
            return command;
        }

        private static string F(double value) => value.ToString("0.0000", CultureInfo.InvariantCulture);

        private static string S(double seconds) => seconds.ToString("0.00", CultureInfo.InvariantCulture);
    }
}
