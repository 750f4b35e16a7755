#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// A scheme that breeds a "more like this" step: every new tile of the step a mutated copy of one member
    /// (no crossover), each different from it, from each other and from every member. The steady state
    /// does; the baseline, whose generations replace everyone, does not.
    /// </summary>
    public interface IMoreLikeThis
    {
        /// <summary>
        /// One step into <paramref name="population"/> from member <paramref name="liked"/> alone: as many offspring as
        /// <see cref="SteadyOptions.LikeOffspring"/> asks (at most as many as may leave), replacing members the settings'
        /// replacement chooses, never <paramref name="liked"/> nor a saved elite.
        /// </summary>
        /// <exception cref="EvolutionException">Bad settings, no such member, no room, or only copies could be bred.</exception>
        StepOutcome BreedLike(Population population, EvolutionSettings settings, int liked, Random random);
    }
}
