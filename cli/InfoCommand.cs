using System;
using System.CommandLine;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo info FILE</c>: a readable summary of one graph.</summary>
    internal static class InfoCommand
    {
        public static Command Create()
        {
            var file = new Argument<string>("FILE") { Description = "A .shadergraph or .shadersubgraph file" };
            var command = new Command("info", "Summarize a graph: format, version hints, targets, lit or unlit, nodes by type, properties and connected blocks.") { file };
            command.SetAction(result => Run(result.GetValue(file)!));
            return command;
        }

        private static int Run(string path)
        {
            try
            {
                Console.Write(GraphSummary.Describe(GraphDocument.Load(path)));
                return 0;
            }
            catch (ShaderGraphFormatException e)
            {
                Console.Error.WriteLine("error: " + e.Message);
                return 1;
            }
        }
    }
}
