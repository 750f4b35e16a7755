#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The render pipeline a target (or a legacy master node) is for.</summary>
    public enum RenderPipeline
    {
        /// <summary>Not known: a custom target, or a legacy master node that works in more than one pipeline.</summary>
        Unknown,
        /// <summary>The Universal Render Pipeline (URP, formerly LWRP).</summary>
        Universal,
        /// <summary>The High Definition Render Pipeline (HDRP).</summary>
        HighDefinition,
        /// <summary>The Built-in Render Pipeline.</summary>
        BuiltIn,
        /// <summary>A Visual Effect Graph output.</summary>
        VisualEffect,
    }
}
