#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// The settings of an evolution session, as the editor window shows them: those every scheme reads,
    /// and the steady state's own (<see cref="Steady"/>). Each scheme validates what it uses
    /// (<see cref="IBreedingScheme.Problems"/>): these shared settings by <see cref="Problems"/>, its own options by theirs.
    /// </summary>
    public sealed class EvolutionSettings
    {
        /// <summary>How many individuals the population holds; constant over the session.</summary>
        public int PopulationSize { get; set; } = 12;

        /// <summary>Mutations applied to each offspring after crossover (in the baseline, to each blank graph: a child of parents gets at most one).</summary>
        public int MutationsPerOffspring { get; set; } = 2;

        /// <summary>How much the look may change (<see cref="StrengthPolicy"/>).</summary>
        public MutationStrength Strength { get; set; } = MutationStrength.Medium;

        /// <summary>Whether mutations may grow the graph.</summary>
        public bool Expansion { get; set; } = true;

        /// <summary>The chance that a drawn expansion applies (0 to 1); in the baseline, the chance that a child of parents is mutated at all.</summary>
        public double ExpansionProbability { get; set; } = 0.5;

        /// <summary>
        /// The algorithm: ShaderEvo's steady state (the default) or the original tool's generational
        /// baseline. Chosen when a session starts and kept for its life.
        /// </summary>
        public SessionMode Mode { get; set; } = SessionMode.Steady;

        /// <summary>Seeded or random start.</summary>
        public StartMode Start { get; set; } = StartMode.Seeded;

        /// <summary>For a random start: lit or unlit graphs.</summary>
        public ShadingModel Shading { get; set; } = ShadingModel.Lit;

        /// <summary>For a random start: the render pipeline of the new graphs.</summary>
        public RenderPipeline Pipeline { get; set; } = RenderPipeline.Universal;

        /// <summary>The seed of the session's one random generator.</summary>
        public int RngSeed { get; set; } = 1;

        /// <summary>The steady state's own options (a baseline session keeps them for its replacements).</summary>
        public SteadyOptions Steady { get; private set; } = new SteadyOptions();

        /// <summary>The pre-screen's candidates per offspring as this mode breeds: <see cref="SteadyOptions.Screen"/> in the steady mode, none in the baseline (the original tool had none).</summary>
        public int? ScreenInEffect => Mode == SessionMode.Steady ? Steady.Screen : null;

        /// <summary>A copy, to override for one step.</summary>
        public EvolutionSettings Clone()
        {
            var copy = (EvolutionSettings)MemberwiseClone();
            copy.Steady = Steady.Clone();
            return copy;
        }

        /// <summary>What is wrong with the shared settings, one line each (empty when they can be used).</summary>
        public IReadOnlyList<string> Problems()
        {
            var problems = new List<string>();
            if (PopulationSize < 2) problems.Add($"population size must be at least 2 (is {PopulationSize})");
            if (PopulationSize > 1000) problems.Add($"population size must be at most 1000 (is {PopulationSize})");
            if (MutationsPerOffspring < 0 || MutationsPerOffspring > 50) problems.Add($"mutations per offspring must be between 0 and 50 (is {MutationsPerOffspring})");
            if (!(ExpansionProbability >= 0 && ExpansionProbability <= 1)) problems.Add($"expansion probability must be between 0 and 1 (is {ExpansionProbability})");
            if (Shading != ShadingModel.Lit && Shading != ShadingModel.Unlit) problems.Add($"random graphs are lit or unlit (is {Shading})");
            if (Pipeline != RenderPipeline.Universal && Pipeline != RenderPipeline.HighDefinition && Pipeline != RenderPipeline.BuiltIn)
                problems.Add($"the pipeline must be URP, HDRP or Built-in (is {Pipeline})");
            return problems;
        }

        /// <summary>Throws when there are <paramref name="problems"/>: "<paramref name="action"/>: " and each, joined.</summary>
        /// <exception cref="EvolutionException">There are problems.</exception>
        public static void Require(IReadOnlyList<string> problems, string action)
        {
            if (problems.Count > 0) throw new EvolutionException(action + ": " + string.Join("; ", problems));
        }
    }
}
