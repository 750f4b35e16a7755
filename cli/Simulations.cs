using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>One simulated session as <c>simulate</c> and <c>simulate-suite</c> run it: files read, previews from the seeds' project.</summary>
    internal static class Simulations
    {
        /// <summary>The graphs the baseline grafts from when none are given: the package's sample seeds (the original tool shipped its own reference graphs).</summary>
        public static IReadOnlyList<string> SampleLibrary() =>
            Directory.EnumerateFiles(Path.Combine(AppContext.BaseDirectory, "samples"), "*.shadergraph").OrderBy(f => f, StringComparer.Ordinal).ToList();

        /// <summary>
        /// Runs a simulated user aiming at <paramref name="target"/> through a session of <paramref name="mode"/> from <paramref name="seedPaths"/>;
        /// <paramref name="steady"/> sets the session's steady-state options beyond the offspring per step.
        /// </summary>
        public static SimulationResult Run(GraphDocument target, IReadOnlyList<string> seedPaths, IReadOnlyList<string> libraryPaths, SessionMode mode,
            MutationStrength? strength, int population, int rng, UserRule rule, int offspring = 2, Action<SteadyOptions>? steady = null)
        {
            if (seedPaths.Count == 0) throw new EvolutionException("give at least one --seed graph");
            var seeds = seedPaths.Select(p => (EvolveOptions.LoadSeed(p), Path.GetFileName(p))).ToList();
            var settings = new EvolutionSettings
            {
                PopulationSize = population,
                Strength = strength ?? BreedingSchemes.DefaultStrength(mode),
                RngSeed = rng,
                Mode = mode,
                Steady = { OffspringPerStep = offspring },
            };
            // The steady state's own options mean nothing to the baseline, which refuses some (a screen).
            if (mode == SessionMode.Steady) steady?.Invoke(settings.Steady);
            var judge = new PreviewJudge(SessionOptions.Resources(seedPaths[0]));
            var session = EvolutionSession.InMemory("simulated session", settings, seeds, judge, libraryPaths.Select(EvolveOptions.LoadSeed).ToList());
            return new SimulatedUser(target, judge, rule).Run(session);
        }

        /// <summary>Writes <paramref name="graph"/> into <paramref name="folder"/> under a free name starting with <paramref name="name"/>; returns the file.</summary>
        public static string WriteNew(GraphDocument graph, string folder, string name)
        {
            Directory.CreateDirectory(folder);
            byte[] bytes = graph.ToBytes();
            for (int n = 0; ; n++)
            {
                string path = Path.Combine(folder, name + (n == 0 ? "" : " " + n) + ".shadergraph");
                if (File.Exists(path)) continue;
                try
                {
                    AtomicFile.CreateNew(path, bytes);
                    return path;
                }
                catch (IOException) when (File.Exists(path))
                {
                }
            }
        }
    }
}
