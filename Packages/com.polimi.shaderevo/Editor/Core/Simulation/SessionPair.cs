#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// Two simulated sessions on the same target with the same random-generator seed, one per mode compared:
    /// the unit <see cref="PairedComparison"/> pairs. <see cref="Project"/> groups the pairs that are not
    /// independent (targets of one project share its look), which the bootstrap resamples together.
    /// </summary>
    public sealed class SessionPair
    {
        /// <summary>A pair of <paramref name="project"/>: whether each mode reached the target, and its user-seconds.</summary>
        public SessionPair(string project, bool candidateReached, double candidateSeconds, bool referenceReached, double referenceSeconds)
        {
            Project = project ?? throw new ArgumentNullException(nameof(project));
            if (!(candidateSeconds >= 0) || !(referenceSeconds >= 0)) throw new ArgumentOutOfRangeException(nameof(candidateSeconds), "user-seconds are 0 or more");
            CandidateReached = candidateReached;
            CandidateSeconds = candidateSeconds;
            ReferenceReached = referenceReached;
            ReferenceSeconds = referenceSeconds;
        }

        /// <summary>The project the target comes from.</summary>
        public string Project { get; }

        /// <summary>Whether the mode under test reached the target.</summary>
        public bool CandidateReached { get; }

        /// <summary>The user-seconds the mode under test spent (to the target when it reached it).</summary>
        public double CandidateSeconds { get; }

        /// <summary>Whether the mode compared against reached the target.</summary>
        public bool ReferenceReached { get; }

        /// <summary>The user-seconds the mode compared against spent.</summary>
        public double ReferenceSeconds { get; }
    }
}
