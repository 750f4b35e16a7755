using System;
using System.CommandLine;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo save DIR ID --to FOLDER</c>: saves a member as an elite.</summary>
    internal static class SaveCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var id = new Argument<string>("ID") { Description = "The member to save" };
            var to = new Option<string>("--to") { Description = "Folder to save into (a Unity project's Assets folder or below); never overwrites", Required = true };
            var command = new Command("save", "Save a member as an ordinary .shadergraph (under a free name) and protect it from removal.") { folder, id, to };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                int which = SessionOptions.ParseId(result.GetValue(id)!);
                Console.WriteLine($"#{which} saved as {session.SaveElite(which, result.GetValue(to)!)}");
                return 0;
            }));
            return command;
        }
    }
}
