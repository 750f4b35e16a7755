using System;
using System.CommandLine;
using System.Linq;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo undo DIR</c>: undoes the last step.</summary>
    internal static class UndoCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var command = new Command("undo", "Undo the last step (run again for earlier ones): the population is restored exactly, files included.") { folder };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                var undone = session.Undo();
                Console.WriteLine($"undid step {undone.Step}: removed {string.Join(", ", undone.Removed.Select(id => "#" + id))}; restored {(undone.Added.Count == 0 ? "none" : string.Join(", ", undone.Added.Select(id => "#" + id)))}");
                return 0;
            }));
            return command;
        }
    }
}
