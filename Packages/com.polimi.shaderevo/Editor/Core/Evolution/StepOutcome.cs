#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// What one step did: its parents (and how they were chosen, "more like this" included), the offspring added, the individuals
    /// removed, and the attempts discarded on the way because they copied a parent, a sibling or a member.
    /// Step 0 is the first population (its variants are bred by the same rule).
    /// </summary>
    public sealed class StepOutcome
    {
        /// <summary>Describes a step.</summary>
        public StepOutcome(int step, IReadOnlyList<int> parents, bool chosenByUser, IReadOnlyList<int> added, IReadOnlyList<int> removed, IReadOnlyList<DiscardedAttempt>? discarded = null,
            bool liked = false)
        {
            Liked = liked;
            Discarded = discarded ?? System.Array.Empty<DiscardedAttempt>();
            Step = step;
            Parents = parents;
            ChosenByUser = chosenByUser;
            Added = added;
            Removed = removed;
        }

        /// <summary>The step's number (1 for the first).</summary>
        public int Step { get; }

        /// <summary>Whether this was a "more like this" step: its one parent's mutated copies (<see cref="IMoreLikeThis"/>).</summary>
        public bool Liked { get; }

        /// <summary>The two parents (one for a "more like this" step).</summary>
        public IReadOnlyList<int> Parents { get; }

        /// <summary>True when the user chose the parents, false for tournament selection.</summary>
        public bool ChosenByUser { get; }

        /// <summary>The offspring's ids.</summary>
        public IReadOnlyList<int> Added { get; }

        /// <summary>The attempts discarded on the way, and why (<c>offspring 1 of #3: a copy of parent #3</c>).</summary>
        public IReadOnlyList<DiscardedAttempt> Discarded { get; }

        /// <summary>The ids removed to make room.</summary>
        public IReadOnlyList<int> Removed { get; }
    }
}
