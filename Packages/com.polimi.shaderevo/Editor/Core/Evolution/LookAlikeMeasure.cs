#nullable enable
namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>How the look check decides that two previews show the same picture (<see cref="SteadyOptions.LookAlike"/>).</summary>
    public enum LookAlikeMeasure
    {
        /// <summary>
        /// The whole tile's image distance (SSIM and mean ΔE) under <see cref="SteadyOptions.LookAlikeDistance"/>: the rule
        /// since the look check began, and the default. A small change over the whole object scores as much as a new highlight.
        /// </summary>
        TileDistance,

        /// <summary>
        /// The largest local change under <see cref="SteadyOptions.LocalLookAlike"/> ΔE: no 8x8 window of the tile differs by
        /// more than that mean ΔE. A new or lost highlight is a change a person sees; a faint shift over the whole sphere is not
        /// (docs/look-alike.md measures both against pairs a person judged).
        /// </summary>
        LargestLocalChange,
    }
}
