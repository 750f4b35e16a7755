using System.CommandLine;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>The <c>shaderevo</c> command-line host.</summary>
    public static class Program
    {
        /// <summary>Runs one command; the exit code is 0 on success.</summary>
        public static int Main(string[] args)
        {
            var root = new RootCommand("ShaderEvo: read, check and evolve Unity Shader Graph files.");
            root.Subcommands.Add(RoundTripCommand.Create());
            root.Subcommands.Add(InfoCommand.Create());
            root.Subcommands.Add(CheckCommand.Create());
            root.Subcommands.Add(UpgradeCommand.Create());
            root.Subcommands.Add(MutateCommand.Create());
            root.Subcommands.Add(CrossCommand.Create());
            return root.Parse(args).Invoke();
        }
    }
}
