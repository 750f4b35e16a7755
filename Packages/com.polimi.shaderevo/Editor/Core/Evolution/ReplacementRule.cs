#nullable enable
namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>Who leaves the steady state's population to make room for a step's offspring (<see cref="SteadyOptions.Replacement"/>).</summary>
    public enum ReplacementRule
    {
        /// <summary>Members drawn at random among the unsaved non-parents (<see cref="RandomReplacement"/>; the paper's rule, and the default).</summary>
        Random,

        /// <summary>The lowest-scored unsaved non-parents first, never the best-scored member (<see cref="WorstReplacement"/>).</summary>
        Worst,
    }
}
