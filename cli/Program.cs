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
            root.Subcommands.Add(InitCommand.Create());
            root.Subcommands.Add(ListCommand.Create());
            root.Subcommands.Add(RateCommand.Create());
            root.Subcommands.Add(BreedCommand.Create());
            root.Subcommands.Add(SaveCommand.Create());
            root.Subcommands.Add(UndoCommand.Create());
            root.Subcommands.Add(RefineCommand.Create());
            root.Subcommands.Add(LineageCommand.Create());
            root.Subcommands.Add(RenderCommand.Create());
            root.Subcommands.Add(SheetCommand.Create());
            root.Subcommands.Add(DemoCommand.Create());
            root.Subcommands.Add(SimulateCommand.Create());
            root.Subcommands.Add(SimulateSuiteCommand.Create());
            root.Subcommands.Add(SimulateCompareCommand.Create());
            return root.Parse(args).Invoke();
        }
    }
}
