using System;
using System.CommandLine;
using System.IO;
using System.Linq;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo breed DIR [--parents A,B | --like ID] [settings overrides] [--json]</c>: one step of the session's mode, a
    /// steady-state step or a baseline generation (whose <c>--parents</c> may list any number of members); <c>--like</c> is a
    /// steady-state "more like this" step from one member.
    /// </summary>
    internal static class BreedCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var parents = new Option<string?>("--parents")
            {
                Description = "Two member ids, A,B (default: tournament selection on the scores); in baseline mode, the marked members, any number (default: those with a positive score)",
            };
            var like = new Option<string?>("--like")
            {
                Description = "More like this: every offspring of the step is a mutated copy of this member alone (no crossover), replacing as many members as may leave (steady mode only)",
            };
            var json = new Option<bool>("--json") { Description = "Print the step as JSON" };
            var options = new SessionOptions();
            var command = new Command("breed", "One step: crossover and mutation of two parents; the offspring replace random members that are neither saved nor parents. In baseline mode, one generation: children of the marked members (thumbs up, or --parents) replace every member; none marked gives a fresh population. Options override the settings for this step, except --lock, which is kept.")
                { folder, parents, like };
            foreach (var option in options.StepOptions) command.Options.Add(option);
            command.Options.Add(options.Lock);
            command.Options.Add(json);
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!, null, SessionOptions.Resources(Path.Combine(result.GetValue(folder)!, "population.json")));
                // A scheme that takes any number of parents breeds a generation from marks (the baseline).
                bool baseline = session.Scheme.ParentChoice == ParentChoice.AnyNumber;
                int[]? chosen = null;
                int? liked = result.GetValue(like) is string likeText ? SessionOptions.ParseId(likeText.Trim()) : (int?)null;
                if (liked != null && result.GetValue(parents) != null) throw new EvolutionException("give --like ID or --parents, not both: \"more like this\" breeds from one member");
                if (result.GetValue(parents) is string text)
                {
                    var parts = text.Split(',');
                    if (!baseline && parts.Length != 2) throw new EvolutionException($"--parents takes two ids, A,B (got '{text}')");
                    chosen = parts.Select(p => SessionOptions.ParseId(p.Trim())).ToArray();
                }
                var outcome = liked is int likedId
                    ? session.BreedLike(likedId, settings => options.Apply(result, settings), settings => options.ApplyLocks(result, settings))
                    : session.Breed(chosen, settings => options.Apply(result, settings), settings => options.ApplyLocks(result, settings));
                if (result.GetValue(json))
                {
                    Console.WriteLine(PlainJson.Print(new JObject
                    {
                        ["step"] = outcome.Step,
                        ["parents"] = new JArray(outcome.Parents),
                        ["selection"] = baseline ? (chosen != null ? "user" : "marks") : outcome.Liked ? "like" : outcome.ChosenByUser ? "user" : "tournament",
                        ["added"] = new JArray(outcome.Added.Select(id => ListCommand.Json(session, session.Member(id)))),
                        ["removed"] = new JArray(outcome.Removed),
                        ["discarded"] = new JArray(outcome.Discarded.Select(d => d.ToString())),
                    }));
                    return 0;
                }
                if (outcome.Liked) Console.WriteLine($"step {outcome.Step}: more like #{outcome.Parents[0]}");
                else if (!baseline) Console.WriteLine($"step {outcome.Step}: parents #{outcome.Parents[0]} and #{outcome.Parents[1]} ({(outcome.ChosenByUser ? "chosen" : "tournament")})");
                else if (outcome.Parents.Count == 0) Console.WriteLine($"step {outcome.Step}: baseline generation, none marked: a fresh population");
                else Console.WriteLine($"step {outcome.Step}: baseline generation from {string.Join(", ", outcome.Parents.Select(id => "#" + id))} ({(chosen != null ? "chosen" : "thumbs up")})");
                foreach (var id in outcome.Added)
                {
                    Console.WriteLine($"added #{id}: {session.FileOf(id)}");
                    foreach (var line in session.Member(id).Operations) Console.WriteLine("  " + line);
                }
                Console.WriteLine("removed " + string.Join(", ", outcome.Removed.Select(id => "#" + id)));
                if (outcome.Discarded.Count > 0)
                    Console.WriteLine($"discarded {outcome.Discarded.Count} attempt{(outcome.Discarded.Count == 1 ? "" : "s")}: {string.Join("; ", outcome.Discarded)}");
                if (session.Settings.Steady.Locks.Count > 0) Console.WriteLine("locked: " + string.Join(", ", session.Settings.Steady.Locks));
                return 0;
            }));
            return command;
        }
    }
}
