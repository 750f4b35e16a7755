using System;
using System.CommandLine;
using System.Linq;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Refine;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo refine DIR [ID] [--strip N] [--pick N | --undo | --finish | --cancel] [--json]</c>: a gallery over one member's
    /// constants. With ID it opens a refine of that member; <c>--pick N</c> picks variant N of the strip shown and shows the next;
    /// <c>--undo</c> takes back the last pick; <c>--finish</c> keeps the last picked variant in the tile's place; <c>--cancel</c>
    /// closes it; with none of them it shows the strip again. The strip's variants are written to <c>DIR/refine/</c>.
    /// </summary>
    internal static class RefineCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var id = new Argument<string?>("ID") { Description = "The member to refine (opens a refine); leave out to act on the refine open", Arity = ArgumentArity.ZeroOrOne };
            var strip = new Option<int?>("--strip") { Description = $"Variants per strip when opening a refine (2 to 9; default {SequentialLineSearch.DefaultStripSize})" };
            var pick = new Option<int?>("--pick") { Description = "Pick variant N (from 1) of the strip shown as the best; the next strip narrows in" };
            var undo = new Option<bool>("--undo") { Description = "Take back the last pick (with none, close the refine)" };
            var finish = new Option<bool>("--finish") { Description = "Close the refine, keeping the last picked variant as a new member in the tile's place" };
            var cancel = new Option<bool>("--cancel") { Description = "Close the refine without changing the population" };
            var json = new Option<bool>("--json") { Description = "Print the strip (or the finishing step) as JSON" };
            var command = new Command("refine", "Refine one member's constants: each round shows a strip of variants along a line a preference model of your picks chooses (Sequential Line Search); pick the best, and the next strip narrows in. Only values move, never nodes or edges.")
                { folder, id, strip, pick, undo, finish, cancel, json };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                string? start = result.GetValue(id);
                int actions = (start != null ? 1 : 0) + (result.GetValue(pick) != null ? 1 : 0) + (result.GetValue(undo) ? 1 : 0) + (result.GetValue(finish) ? 1 : 0) + (result.GetValue(cancel) ? 1 : 0);
                if (actions > 1) throw new EvolutionException("give one of ID, --pick N, --undo, --finish and --cancel");
                if (result.GetValue(strip) != null && start == null) throw new EvolutionException("--strip is for opening a refine: give the member's ID too");
                if (result.GetValue(finish))
                {
                    var outcome = session.FinishRefine();
                    int added = outcome.Added.Single();
                    if (result.GetValue(json)) Console.WriteLine(PlainJson.Print(new JObject
                    {
                        ["step"] = outcome.Step,
                        ["added"] = new JArray(ListCommand.Json(session, session.Member(added))),
                        ["removed"] = new JArray(outcome.Removed),
                    }));
                    else
                    {
                        Console.WriteLine($"step {outcome.Step}: refined #{outcome.Parents[0]}");
                        Console.WriteLine($"added #{added}: {session.FileOf(added)}");
                        foreach (var line in session.Member(added).Operations) Console.WriteLine("  " + line);
                        Console.WriteLine("removed " + string.Join(", ", outcome.Removed.Select(r => "#" + r)));
                    }
                    return 0;
                }
                if (result.GetValue(cancel))
                {
                    int member = session.Refining?.Member ?? 0;
                    session.CancelRefine();
                    Console.WriteLine(result.GetValue(json) ? PlainJson.Print(new JObject { ["refine"] = null }) : $"cancelled the refine of #{member}; the population is unchanged");
                    return 0;
                }
                if (start != null) session.StartRefine(SessionOptions.ParseId(start), result.GetValue(strip) ?? SequentialLineSearch.DefaultStripSize);
                else if (result.GetValue(pick) is int variant) session.PickVariant(variant);
                else if (result.GetValue(undo))
                {
                    if (session.UndoPick() == null)
                    {
                        Console.WriteLine(result.GetValue(json) ? PlainJson.Print(new JObject { ["refine"] = null }) : "no pick to take back: the refine is closed");
                        return 0;
                    }
                }
                else if (session.Refining == null) throw new EvolutionException("no refine is open: start one on a member with shaderevo refine DIR ID");
                else session.ShowStrip();
                if (result.GetValue(json)) Console.WriteLine(PlainJson.Print(Json(session)));
                else Print(session);
                return 0;
            }));
            return command;
        }

        /// <summary>The refine open, as <c>refine --json</c> prints it.</summary>
        public static JObject Json(EvolutionSession session)
        {
            var refine = session.Refining!;
            return new JObject
            {
                ["member"] = refine.Member,
                ["round"] = refine.Rounds.Count,
                ["picks"] = refine.Picks,
                ["constants"] = session.RefineBox().Dimensions,
                ["variants"] = new JArray(Enumerable.Range(1, refine.StripSize).Select(v => new JObject
                {
                    ["variant"] = v,
                    ["file"] = session.StripFileOf(v),
                    ["point"] = new JArray(refine.Current.Points[v - 1].Select(PlainJson.Number)),
                })),
            };
        }

        private static void Print(EvolutionSession session)
        {
            var refine = session.Refining!;
            Console.WriteLine($"refine of #{refine.Member}: round {refine.Rounds.Count}, {refine.Picks} pick{(refine.Picks == 1 ? "" : "s")}, {session.RefineBox().Dimensions} constants");
            Console.WriteLine("  variant  file");
            for (int v = 1; v <= refine.StripSize; v++)
            {
                string file = System.IO.Path.GetRelativePath(session.Folder, session.StripFileOf(v)).Replace('\\', '/');
                Console.WriteLine($"  {v,7}  {file}{(v == 1 ? (refine.Picks == 0 ? "  (the tile)" : "  (best so far)") : "")}");
            }
            Console.WriteLine($"pick the best with: shaderevo refine DIR --pick N; keep it with --finish");
        }
    }
}
