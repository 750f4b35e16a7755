#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>Whether a target's material reacts to lights.</summary>
    public enum ShadingModel
    {
        /// <summary>Neither lit nor unlit (decal, fullscreen, custom, or no target at all).</summary>
        Other,
        /// <summary>Lit: PBR-style surface inputs (Metallic, Smoothness, Normal, ...).</summary>
        Lit,
        /// <summary>Unlit: the color is output as is.</summary>
        Unlit,
    }
}
