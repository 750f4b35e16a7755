#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// A pre-screen of a step's offspring: the step breeds <see cref="Breadth"/> candidates per offspring wanted
    /// (each through the offspring filters), and the screen chooses which of them the user sees. A screen that
    /// is not confident enough for a step says breadth 1, and the step breeds as it would without one.
    /// </summary>
    public interface IOffspringScreen
    {
        /// <summary>
        /// How many candidates per offspring wanted the coming step into <paramref name="population"/> breeds
        /// (1: unscreened); <paramref name="userParents"/> are the parents the user chose for it (empty when none).
        /// </summary>
        int Breadth(Population population, EvolutionSettings settings, IReadOnlyList<int> userParents);

        /// <summary>Up to <paramref name="count"/> of <paramref name="candidates"/> (each passed the filters), best first, with a line each saying why.</summary>
        IReadOnlyList<(Candidate Candidate, string Why)> Choose(IReadOnlyList<Candidate> candidates, int count, BreedingRound round);
    }
}
