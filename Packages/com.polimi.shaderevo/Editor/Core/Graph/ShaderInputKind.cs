#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The kinds of blackboard input.</summary>
    public enum ShaderInputKind
    {
        /// <summary>A material property (float, color, texture, ...).</summary>
        Property,
        /// <summary>A shader keyword.</summary>
        Keyword,
        /// <summary>A sub-graph dropdown (Shader Graph 12+).</summary>
        Dropdown,
    }
}
