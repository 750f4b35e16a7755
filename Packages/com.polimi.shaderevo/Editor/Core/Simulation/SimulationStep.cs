#nullable enable
namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>What the user did on one screen: the step it looked at, the actions and user-seconds spent there and in all, and the best distance seen so far.</summary>
    public sealed class SimulationStep
    {
        /// <summary>Describes one screen.</summary>
        public SimulationStep(int step, int actions, int totalActions, double best, double closestOnScreen, int newTiles, double seconds, double totalSeconds, bool strip = false)
        {
            Strip = strip;
            NewTiles = newTiles;
            Seconds = seconds;
            TotalSeconds = totalSeconds;
            Step = step;
            Actions = actions;
            TotalActions = totalActions;
            Best = best;
            ClosestOnScreen = closestOnScreen;
        }

        /// <summary>Whether this screen was a refine strip (<see cref="UserRule.RefineWithin"/>) rather than the population's grid.</summary>
        public bool Strip { get; }

        /// <summary>Tiles on this screen the user had not seen before.</summary>
        public int NewTiles { get; }

        /// <summary>The user's modelled seconds on this screen (<see cref="UserTime.Screen"/>), its next-screen click included.</summary>
        public double Seconds { get; }

        /// <summary>The user's modelled seconds so far, this screen's included.</summary>
        public double TotalSeconds { get; }

        /// <summary>The step whose screen this was (0: the first population).</summary>
        public int Step { get; }

        /// <summary>Actions spent on this screen.</summary>
        public int Actions { get; }

        /// <summary>Actions spent so far, this screen's included.</summary>
        public int TotalActions { get; }

        /// <summary>The smallest distance to the target seen so far.</summary>
        public double Best { get; }

        /// <summary>The smallest distance on this screen.</summary>
        public double ClosestOnScreen { get; }
    }
}
