#nullable enable
namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>Which algorithm a simulated session runs.</summary>
    public enum SessionMode
    {
        /// <summary>ShaderEvo's steady-state breeding (<see cref="Evolution.Breeder"/>).</summary>
        Steady,

        /// <summary>The original tool's generational algorithm (<see cref="Evolution.Baseline.BaselineBreeder"/>).</summary>
        Baseline,
    }
}
