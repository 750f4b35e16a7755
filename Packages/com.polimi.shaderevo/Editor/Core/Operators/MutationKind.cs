#nullable enable
namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>What a mutation does to the graph, as the strength policy tells them apart.</summary>
    public enum MutationKind
    {
        /// <summary>Moves a constant (an unconnected input, a block's value, a color, a property default).</summary>
        Constant,
        /// <summary>Sets a node setting to another allowed value.</summary>
        Preset,
        /// <summary>Replaces a node by another of the same slot signature.</summary>
        Replace,
        /// <summary>Swaps noise nodes for one another.</summary>
        SwapNoise,
        /// <summary>Brings time into a constant.</summary>
        Animate,
        /// <summary>Grows a subtree or wraps an edge in a new node.</summary>
        Grow,
        /// <summary>Bypasses a node or cuts a branch.</summary>
        Shrink,
    }
}
