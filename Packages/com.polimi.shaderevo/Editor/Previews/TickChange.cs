#nullable enable
namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>What a preview tick changed, so the window redraws no more than that.</summary>
    internal enum TickChange
    {
        /// <summary>Nothing.</summary>
        None,

        /// <summary>Only pictures (an animated light, a new render of a ready tile).</summary>
        Pictures,

        /// <summary>Tile states or the population (compiled, broken, replaced, cancelled).</summary>
        Tiles,
    }
}
