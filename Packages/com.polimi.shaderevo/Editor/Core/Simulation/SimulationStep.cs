#nullable enable
namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>What the user did on one screen: the step it looked at, the actions spent there and in all, and the best distance seen so far.</summary>
    public sealed class SimulationStep
    {
        /// <summary>Describes one screen.</summary>
        public SimulationStep(int step, int actions, int totalActions, double best, double closestOnScreen)
        {
            Step = step;
            Actions = actions;
            TotalActions = totalActions;
            Best = best;
            ClosestOnScreen = closestOnScreen;
        }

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
