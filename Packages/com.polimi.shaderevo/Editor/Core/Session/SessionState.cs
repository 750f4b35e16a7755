#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>Everything a session folder's population file holds.</summary>
    public sealed class SessionState
    {
        /// <summary>Bundles a session's state.</summary>
        public SessionState(EvolutionSettings settings, SessionRandom random, Population population, List<UndoSnapshot> undo, List<StepOutcome> steps)
        {
            Steps = steps;
            Settings = settings;
            Random = random;
            Population = population;
            Undo = undo;
        }

        /// <summary>
        /// How many commits made this state (0 for a new session, and for files from before the count). A
        /// commit writes the next one, and only over the revision it read: a writer whose view is stale
        /// refuses instead of overwriting another's work.
        /// </summary>
        public long Revision { get; set; }

        /// <summary>The session's settings.</summary>
        public EvolutionSettings Settings { get; set; }

        /// <summary>The one random generator, at its current state.</summary>
        public SessionRandom Random { get; }

        /// <summary>The members and every record.</summary>
        public Population Population { get; }

        /// <summary>What each step did (step 0 is the first population), oldest first; undoing a step removes its record.</summary>
        public List<StepOutcome> Steps { get; }

        /// <summary>The refine in progress (<see cref="Core.Refine.RefineState"/>), or null.</summary>
        public Refine.RefineState? Refine { get; set; }

        /// <summary>Snapshots for undo, oldest first.</summary>
        public List<UndoSnapshot> Undo { get; }
    }
}
