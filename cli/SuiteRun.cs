using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>One session of the suite: its noise level, target, mode and random-generator seed, and what came of it.</summary>
    internal sealed class SuiteRun
    {
        public SuiteRun(double noise, int number, SuiteTarget target, SessionMode mode, int rng, SimulationResult result, double seconds)
        {
            Noise = noise;
            Number = number;
            Target = target;
            Mode = mode;
            Rng = rng;
            Result = result;
            Seconds = seconds;
        }

        /// <summary>The user's noise level.</summary>
        public double Noise { get; }

        /// <summary>The target's number in targets.tsv.</summary>
        public int Number { get; }

        /// <summary>The target.</summary>
        public SuiteTarget Target { get; }

        /// <summary>The mode run.</summary>
        public SessionMode Mode { get; }

        /// <summary>The session's (and the noise's) random-generator seed.</summary>
        public int Rng { get; }

        /// <summary>What the simulated user reached.</summary>
        public SimulationResult Result { get; }

        /// <summary>Wall-clock seconds the session took.</summary>
        public double Seconds { get; }
    }
}
