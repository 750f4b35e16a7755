#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The stage an output block belongs to.</summary>
    public enum ShaderStage
    {
        /// <summary>Vertex stage (Position, Normal, Tangent).</summary>
        Vertex,
        /// <summary>Fragment stage (Base Color, Alpha, ...).</summary>
        Fragment,
    }
}
