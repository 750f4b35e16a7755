using System;
using System.CommandLine;
using System.IO;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo cross A B --out DIR [--rng S]</c>: writes the two offspring of a subtree crossover.</summary>
    internal static class CrossCommand
    {
        public static Command Create()
        {
            var first = new Argument<string>("A") { Description = "First parent graph" };
            var second = new Argument<string>("B") { Description = "Second parent graph" };
            var output = EvolveOptions.Out();
            var rng = EvolveOptions.Rng();
            var command = new Command("cross", "Exchange subtrees between two graphs (whole blocks, or inside trees where the types fit); writes both offspring.") { first, second, output, rng };
            command.SetAction(result => Run(result.GetValue(first)!, result.GetValue(second)!, result.GetValue(output)!, result.GetValue(rng)));
            return command;
        }

        private static int Run(string a, string b, string folder, int seed)
        {
            return SessionOptions.Guard(() =>
            {
                var parentA = EvolveOptions.LoadSeed(a);
                var parentB = EvolveOptions.LoadSeed(b);
                var names = new[]
                {
                    Path.Combine(folder, $"{EvolveOptions.BaseName(a)} x {EvolveOptions.BaseName(b)} 1.shadergraph"),
                    Path.Combine(folder, $"{EvolveOptions.BaseName(b)} x {EvolveOptions.BaseName(a)} 2.shadergraph"),
                };
                EvolveOptions.RequireNew(names);
                Directory.CreateDirectory(folder);
                var (childA, childB, operations) = new SubtreeCrossover(NodeCatalog.Default).Cross(parentA, parentB, new Random(seed));
                childA.Save(names[0]);
                childB.Save(names[1]);
                foreach (var name in names)
                {
                    Console.WriteLine(name);
                    foreach (var operation in operations) Console.WriteLine("  " + operation);
                }
                if (operations.Count == 0) Console.WriteLine("  (nothing could be exchanged: the offspring equal their parents)");
                return 0;
            });
        }
    }
}
