using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>What one run of <c>simulate-suite</c> does: its targets, sessions, users and output folder.</summary>
    internal sealed class SuitePlan
    {
        /// <summary>The corpus folder (MANIFEST.tsv and files/).</summary>
        public string Corpus { get; set; } = "";

        /// <summary>Where the results go.</summary>
        public string Output { get; set; } = "";

        /// <summary>Same-project pairs.</summary>
        public int Pairs { get; set; }

        /// <summary>Edited targets, or null for all.</summary>
        public int? Edited { get; set; }

        /// <summary>Random-generator seeds per target, mode and noise level.</summary>
        public int Runs { get; set; }

        /// <summary>Actions per session, and its step limit.</summary>
        public int Budget { get; set; }

        /// <summary>Population size.</summary>
        public int Population { get; set; }

        /// <summary>Success: within this fraction of the seed's distance to the target.</summary>
        public double Threshold { get; set; }

        /// <summary>Sessions run at once.</summary>
        public int Jobs { get; set; }

        /// <summary>Offspring per steady-state step.</summary>
        public int Offspring { get; set; }

        /// <summary>The simulated user's noise levels, run in turn.</summary>
        public IReadOnlyList<double> Noises { get; set; } = Array.Empty<double>();

        /// <summary>Sets each session's steady-state options beyond the offspring per step (the replacement rule, "more like this").</summary>
        public Action<SteadyOptions> Steady { get; set; } = _ => { };

        /// <summary>The modes compared.</summary>
        public IReadOnlyList<SessionMode> Modes { get; set; } = Array.Empty<SessionMode>();
    }
}
