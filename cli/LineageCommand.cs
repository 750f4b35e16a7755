using System;
using System.CommandLine;
using System.Linq;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo lineage DIR ID</c>: the ancestry tree of an individual.</summary>
    internal static class LineageCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var id = new Argument<string>("ID") { Description = "Any individual the session has had, removed ones included" };
            var command = new Command("lineage", "Print the ancestry of an individual, with the operations that made each one.") { folder, id };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                int which = SessionOptions.ParseId(result.GetValue(id)!);
                session.Record(which);
                Console.Write(LineageTree.Render(session.Records, session.Members.Select(m => m.Id).ToList(), which));
                return 0;
            }));
            return command;
        }
    }
}
