using System;
using System.CommandLine;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo mutate SEED --count N --out DIR ...</c>: writes mutated variants of a graph.</summary>
    internal static class MutateCommand
    {
        public static Command Create()
        {
            var seed = new Argument<string>("SEED") { Description = "The graph to vary (legacy graphs are upgraded in memory; the file is only read)" };
            var count = new Option<int>("--count") { Description = "How many variants to write", DefaultValueFactory = _ => 8 };
            var output = EvolveOptions.Out();
            var strength = new Option<string>("--strength") { Description = "low, medium or high", DefaultValueFactory = _ => "medium" };
            strength.AcceptOnlyFromAmong("low", "medium", "high");
            var mutations = new Option<int>("--mutations") { Description = "Mutations per variant", DefaultValueFactory = _ => 2 };
            var expand = new Option<double>("--expand") { Description = "Probability that a drawn graph expansion applies (0 to 1)", DefaultValueFactory = _ => 0.5 };
            var noExpand = new Option<bool>("--no-expand") { Description = "Never grow the graph" };
            var rng = EvolveOptions.Rng();
            var command = new Command("mutate", "Write mutated variants of a shader graph; each file is printed with the operations applied.")
                { seed, count, output, strength, mutations, expand, noExpand, rng };
            command.SetAction(result => Run(result.GetValue(seed)!, result.GetValue(count), result.GetValue(output)!,
                EvolveOptions.Strength(result.GetValue(strength)!), result.GetValue(mutations),
                result.GetValue(noExpand) ? 0 : result.GetValue(expand), result.GetValue(rng)));
            return command;
        }

        private static int Run(string seedPath, int count, string folder, MutationStrength strength, int perVariant, double expansion, int seed)
        {
            string? wrong = count < 1 ? "--count must be at least 1" : perVariant < 1 ? "--mutations must be at least 1"
                : expansion < 0 || expansion > 1 ? "--expand must be between 0 and 1" : null;
            if (wrong != null)
            {
                Console.Error.WriteLine("error: " + wrong);
                return 1;
            }
            return SessionOptions.Guard(() =>
            {
                var parent = EvolveOptions.LoadSeed(seedPath);
                var names = Enumerable.Range(1, count).Select(i => Path.Combine(folder, $"{EvolveOptions.BaseName(seedPath)} Variant {i:000}.shadergraph")).ToArray();
                EvolveOptions.RequireNew(names);
                Directory.CreateDirectory(folder);
                var mutator = new Mutator(StandardMutations.Create(NodeCatalog.Default, expansion), NodeCatalog.Default);
                var random = new Random(seed);
                for (int i = 0; i < count; i++)
                {
                    var (child, operations) = mutator.Mutate(parent, perVariant, strength, random);
                    child.Save(names[i]);
                    Console.WriteLine(names[i]);
                    foreach (var operation in operations) Console.WriteLine("  " + operation);
                }
                return 0;
            });
        }
    }
}
