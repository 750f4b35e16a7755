#nullable enable
namespace Polimi.ShaderEvo.Core.Window
{
    /// <summary>Where a tile's GPU preview is: the window shows the software preview until it is <see cref="Ready"/>.</summary>
    public enum TileState
    {
        /// <summary>Its graph is written; Unity has not started importing it.</summary>
        Queued,
        /// <summary>Unity is importing the graph or compiling its shader.</summary>
        Compiling,
        /// <summary>The shader compiled; the GPU preview is shown.</summary>
        Ready,
        /// <summary>The shader has errors; the tile says so and never shows it as if fine.</summary>
        Error,
        /// <summary>It had errors and a new offspring took its place (its id is no longer a member).</summary>
        Replaced,
    }
}
