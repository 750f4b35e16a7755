using System;
using System.CommandLine;
using System.IO;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>Options and helpers shared by the commands that breed graphs.</summary>
    internal static class EvolveOptions
    {
        public static Option<string> Out() => new Option<string>("--out") { Description = "Folder to write the new graphs into (created if missing)", Required = true };

        public static Option<int> Rng() => new Option<int>("--rng") { Description = "Seed of the random generator: the same seed and arguments give the same bytes", DefaultValueFactory = _ => 1 };

        /// <summary>Reads a graph to breed from (upgraded in memory if legacy; the file is only read), refusing an invalid one with its errors.</summary>
        public static GraphDocument LoadSeed(string path) => SeedLoader.Load(path, new GraphValidator(NodeCatalog.Default));

        /// <summary>Fails with a clear message when any of the files exists: outputs never overwrite.</summary>
        public static void RequireNew(string[] paths)
        {
            foreach (var path in paths)
                if (File.Exists(path)) throw new IOException($"{path}: already exists; choose another --out folder");
        }

        /// <summary>A strength option's value (the parser has already limited it to low, medium or high).</summary>
        public static MutationStrength Strength(string value) => StrengthPolicy.FromName(value) ?? MutationStrength.Medium;

        public static string BaseName(string path) => Path.GetFileNameWithoutExtension(path);
    }
}
