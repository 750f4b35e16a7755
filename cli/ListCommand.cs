using System;
using System.CommandLine;
using System.Linq;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Preference;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo list DIR [--json]</c>: the members with their scores, origins and files.</summary>
    internal static class ListCommand
    {
        public static Command Create()
        {
            var folder = SessionFolder();
            var json = new Option<bool>("--json") { Description = "Print the session as JSON" };
            var command = new Command("list", "List the members of a session: id, score, saved, parents, step born, file.") { folder, json };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                if (result.GetValue(json)) Console.WriteLine(PlainJson.Print(Json(session)));
                else PrintTable(session);
                return 0;
            }));
            return command;
        }

        public static Argument<string> SessionFolder() => new Argument<string>("DIR") { Description = "The session folder (made by shaderevo init)" };

        public static void PrintTable(EvolutionSession session)
        {
            Console.WriteLine($"step {session.Step}, {session.Members.Count} members{", " + BreedingSchemes.Name(session.Scheme.Mode) + " mode"}{(session.CanUndo ? "" : ", nothing to undo")}");
            if (session.Settings.Steady.Locks.Count > 0) Console.WriteLine("locked: " + string.Join(", ", session.Settings.Steady.Locks));
            if (session.Settings.Steady.Screen != null) Console.WriteLine(session.Screening);
            if (session.Refining is { } refine) Console.WriteLine($"refining #{refine.Member}: round {refine.Rounds.Count} (shaderevo refine DIR shows the strip)");
            Console.WriteLine("  id  score  up  down  saved  born  parents  file");
            foreach (var member in session.Members)
                Console.WriteLine($"{member.Id,4}  {member.Score,5}  {member.Ups,2}  {member.Downs,4}  {(member.Saved ? "yes" : "no"),5}  {member.Born,4}  {Parents(member),-7}  {Relative(session, member)}");
        }

        public static JObject Json(EvolutionSession session)
        {
            var json = new JObject
            {
                ["folder"] = session.Folder,
                ["step"] = session.Step,
                ["canUndo"] = session.CanUndo,
                ["settings"] = SessionFile.WriteSettings(session.Settings),
                ["screening"] = Json(session.Screening),
                ["individuals"] = new JArray(session.Members.Select(member => Json(session, member))),
            };
            // Only while a refine is open (as refine --json prints it), so other sessions print what they printed.
            if (session.Refining != null) json["refine"] = RefineCommand.Json(session);
            return json;
        }

        /// <summary>Whether the session pre-screens offspring, with how many candidates each, and its model's confidence now (nulls while off or unknown).</summary>
        public static JObject Json(ScreeningStatus status) => new JObject
        {
            ["on"] = status.On,
            ["candidates"] = status.Candidates,
            ["preferences"] = status.Confidence?.Preferences,
            ["accuracy"] = status.Confidence?.Accuracy is double accuracy ? PlainJson.Number(Math.Round(accuracy, 4)) : null,
            ["screensNextStep"] = status.Confidence?.Open ?? false,
        };

        /// <summary>A member as <c>list --json</c> and <c>breed --json</c> print it.</summary>
        public static JObject Json(EvolutionSession session, Individual member) => new JObject
        {
            ["id"] = member.Id,
            ["file"] = session.FileOf(member.Id),
            ["score"] = member.Score,
            ["ups"] = member.Ups,
            ["downs"] = member.Downs,
            ["saved"] = member.Saved,
            ["savedTo"] = new JArray(member.SavedTo),
            ["parents"] = new JArray(member.Parents),
            ["born"] = member.Born,
            ["operations"] = new JArray(member.Operations),
        };

        private static string Parents(Individual member) => member.Parents.Count == 0 ? "-" : string.Join(",", member.Parents);

        private static string Relative(EvolutionSession session, Individual member) =>
            System.IO.Path.GetRelativePath(session.Folder, session.FileOf(member.Id)).Replace('\\', '/');
    }
}
