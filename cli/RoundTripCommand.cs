using System;
using System.Collections.Generic;
using System.CommandLine;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo roundtrip PATH...</c>: reads and writes each file in memory and reports those that change.</summary>
    internal static class RoundTripCommand
    {
        public static Command Create()
        {
            var paths = new Argument<string[]>("PATH")
            {
                Description = "Shader Graph files, or folders searched recursively for .shadergraph and .shadersubgraph files",
                Arity = ArgumentArity.OneOrMore,
            };
            var command = new Command("roundtrip", "Read and re-write each file in memory; exit 0 only when every file comes back byte-identical.") { paths };
            command.SetAction(result => Run(result.GetValue(paths)!));
            return command;
        }

        private static int Run(string[] paths)
        {
            var missing = new List<string>();
            var files = ShaderGraphFiles.Find(paths, missing);
            foreach (var path in missing) Console.WriteLine($"{path}: no such file or folder");
            int identical = 0, changed = 0, unreadable = missing.Count;
            foreach (var file in files)
            {
                var result = RoundTrip.Check(file);
                switch (result.Outcome)
                {
                    case RoundTripOutcome.Identical:
                        identical++;
                        break;
                    case RoundTripOutcome.Changed:
                        changed++;
                        Console.WriteLine($"{file}: changed, {result.Detail}");
                        break;
                    default:
                        unreadable++;
                        Console.WriteLine($"unreadable: {result.Detail}");
                        break;
                }
            }
            Console.WriteLine($"roundtrip: {files.Count + missing.Count} files, {identical} identical, {changed} changed, {unreadable} unreadable");
            return changed == 0 && unreadable == 0 && files.Count > 0 ? 0 : 1;
        }
    }
}
