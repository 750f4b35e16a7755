#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The two on-disk formats of Shader Graph files.</summary>
    public enum DocumentFormat
    {
        /// <summary>Shader Graph 8 and older: one JSON object, nodes and slots as JSON nested in strings.</summary>
        Legacy,
        /// <summary>Shader Graph 10 to 17: one JSON object per graph object, separated by blank lines.</summary>
        MultiJson,
    }
}
