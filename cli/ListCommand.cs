using System;
using System.CommandLine;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Json;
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
                if (result.GetValue(json)) Console.WriteLine(JsonPrinter.Print(Json(session), 0, "\n"));
                else PrintTable(session);
                return 0;
            }));
            return command;
        }

        public static Argument<string> SessionFolder() => new Argument<string>("DIR") { Description = "The session folder (made by shaderevo init)" };

        public static void PrintTable(EvolutionSession session)
        {
            Console.WriteLine($"step {session.Step}, {session.Members.Count} members{(session.CanUndo ? "" : ", nothing to undo")}");
            if (session.Settings.Locks.Count > 0) Console.WriteLine("locked: " + string.Join(", ", session.Settings.Locks));
            Console.WriteLine("  id  score  up  down  saved  born  parents  file");
            foreach (var member in session.Members)
                Console.WriteLine($"{member.Id,4}  {member.Score,5}  {member.Ups,2}  {member.Downs,4}  {(member.Saved ? "yes" : "no"),5}  {member.Born,4}  {Parents(member),-7}  {Relative(session, member)}");
        }

        public static JsonObject Json(EvolutionSession session)
        {
            var individuals = new JsonArray();
            foreach (var member in session.Members) individuals.Add(Json(session, member));
            return new JsonObject()
                .Set("folder", new JsonString(session.Folder))
                .Set("step", JsonNumber.FromInteger(session.Step))
                .Set("canUndo", JsonLiteral.FromBoolean(session.CanUndo))
                .Set("settings", SessionFile.WriteSettings(session.Settings))
                .Set("individuals", individuals);
        }

        /// <summary>A member as <c>list --json</c> and <c>breed --json</c> print it.</summary>
        public static JsonObject Json(EvolutionSession session, Individual member) => new JsonObject()
            .Set("id", JsonNumber.FromInteger(member.Id))
            .Set("file", new JsonString(session.FileOf(member.Id)))
            .Set("score", JsonNumber.FromInteger(member.Score))
            .Set("ups", JsonNumber.FromInteger(member.Ups))
            .Set("downs", JsonNumber.FromInteger(member.Downs))
            .Set("saved", JsonLiteral.FromBoolean(member.Saved))
            .Set("savedTo", JsonArray.OfStrings(member.SavedTo))
            .Set("parents", JsonArray.OfIntegers(member.Parents))
            .Set("born", JsonNumber.FromInteger(member.Born))
            .Set("operations", JsonArray.OfStrings(member.Operations));

        private static string Parents(Individual member) => member.Parents.Count == 0 ? "-" : string.Join(",", member.Parents);

        private static string Relative(EvolutionSession session, Individual member) =>
            System.IO.Path.GetRelativePath(session.Folder, session.FileOf(member.Id)).Replace('\\', '/');
    }
}
