#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>The population as it was just before a step: what undoing that step restores.</summary>
    public sealed class UndoSnapshot
    {
        /// <summary>Describes the state before step <paramref name="step"/>.</summary>
        public UndoSnapshot(int step, IReadOnlyList<int> members, IReadOnlyDictionary<int, (int Ups, int Downs)> votes)
        {
            Step = step;
            Members = members;
            Votes = votes;
        }

        /// <summary>The step this snapshot undoes.</summary>
        public int Step { get; }

        /// <summary>The members before the step, in order.</summary>
        public IReadOnlyList<int> Members { get; }

        /// <summary>Each member's votes before the step.</summary>
        public IReadOnlyDictionary<int, (int Ups, int Downs)> Votes { get; }
    }
}
