using System;
using System.CommandLine;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// <c>shaderevo demo [--out DIR]</c>: a short scripted session from the package's sample seed, with
    /// a simulated user who rates every offspring by a fixed rule (see <see cref="Rate"/>).
    /// </summary>
    internal static class DemoCommand
    {
        private const int Steps = 12;

        /// <summary>The sample seed, copied next to the executable from the package's Samples~ at build time.</summary>
        public static string SampleSeed => Path.Combine(AppContext.BaseDirectory, "samples", "Noise Seed.shadergraph");

        public static Command Create()
        {
            var output = new Option<string?>("--out") { Description = "Folder for the demo (default: a new shaderevo-demo folder here)" };
            var command = new Command("demo", "Run a short scripted evolution session from the sample seed and print where the results are.") { output };
            command.SetAction(result => SessionOptions.Guard(() => Run(result.GetValue(output))));
            return command;
        }

        private static int Run(string? output)
        {
            string folder = output ?? FreeFolder("shaderevo-demo");
            if (Directory.Exists(folder) && Directory.EnumerateFileSystemEntries(folder).Any())
                throw new EvolutionException($"{Path.GetFullPath(folder)} already holds files; give a new --out folder");
            string sessionFolder = Path.Combine(folder, "session");
            string elites = Path.Combine(folder, "Assets", "ShaderEvo Elites");
            var settings = new EvolutionSettings { PopulationSize = 8, RngSeed = 2026 };
            var session = EvolutionSession.Create(sessionFolder, settings, new[] { SampleSeed });
            Console.WriteLine($"demo: a session of {settings.PopulationSize} from {Path.GetFileName(SampleSeed)}, {Steps} steps, a simulated user rating every offspring");
            Console.WriteLine("  the rule: thumbs up when an offspring has more nodes than its first parent, down when it has fewer,");
            Console.WriteLine("  and one more up when something drives its Emission; the user picks the two best parents at steps 4 and 8,");
            Console.WriteLine("  saves the best member after step 6, and undoes step 10 once.");
            bool undone = false;
            for (int step = 1; step <= Steps; step++)
            {
                int[]? parents = step == 4 || step == 8
                    ? session.Members.OrderByDescending(m => m.Score).ThenBy(m => m.Id).Take(2).Select(m => m.Id).ToArray() : null;
                var outcome = session.Breed(parents);
                Console.WriteLine($"step {outcome.Step}: #{outcome.Parents[0]} x #{outcome.Parents[1]} ({(outcome.ChosenByUser ? "chosen by the user" : "tournament")}) -> "
                    + string.Join(", ", outcome.Added.Select(id => $"#{id} {Rate(session, id)}")) + $"; removed {string.Join(", ", outcome.Removed.Select(id => "#" + id))}");
                if (step == 6)
                {
                    var best = session.Members.OrderByDescending(m => m.Score).ThenBy(m => m.Id).First();
                    Console.WriteLine($"  saved #{best.Id} (score {best.Score}) as {session.SaveElite(best.Id, elites)}");
                }
                if (step == 10 && !undone)
                {
                    var back = session.Undo();
                    Console.WriteLine($"  undo: step {back.Step} taken back");
                    undone = true;
                    step--;
                }
            }
            Console.WriteLine();
            ListCommand.PrintTable(session);
            Console.WriteLine();
            Console.WriteLine($"session: {session.Folder}");
            Console.WriteLine($"elites:  {Path.GetFullPath(elites)}");
            Console.WriteLine($"next:    dotnet run --project cli -- lineage \"{session.Folder}\" {session.Members.Max(m => m.Id)}");
            return 0;
        }

        /// <summary>The simulated user's rule, applied to a new offspring; returns what it gave.</summary>
        private static string Rate(EvolutionSession session, int id)
        {
            var child = session.Member(id);
            // Parents are never removed by the step that used them, so the first parent is still a member.
            int nodes = Nodes(child.Document!);
            int parentNodes = Nodes(session.Member(child.Parents[0]).Document!);
            string given = "";
            if (nodes != parentNodes)
            {
                session.Rate(id, nodes > parentNodes ? Vote.Up : Vote.Down);
                given = nodes > parentNodes ? "up" : "down";
            }
            var genome = new GenomeView(child.Document!);
            var emission = genome.Block("SurfaceDescription.Emission");
            if (emission != null && genome.Subtree(emission).Count > 0)
            {
                session.Rate(id, Vote.Up);
                given += given.Length > 0 ? "+up" : "up";
            }
            return given.Length == 0 ? "(no vote)" : $"({given})";
        }

        private static int Nodes(GraphDocument document) => document.Nodes.Count(n => n.Kind != NodeKind.Block);

        private static string FreeFolder(string name)
        {
            string candidate = name;
            for (int i = 2; Directory.Exists(candidate) || File.Exists(candidate); i++) candidate = $"{name}-{i}";
            return candidate;
        }
    }
}
