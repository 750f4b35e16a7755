#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The roles a node can play in a graph, as far as the document structure is concerned.</summary>
    public enum NodeKind
    {
        /// <summary>An ordinary node (math, noise, texture sampling, ..., or a custom node type).</summary>
        Regular,
        /// <summary>A block of the master stack (<c>BlockNode</c>, Shader Graph 10+).</summary>
        Block,
        /// <summary>A legacy master node (Shader Graph 8 and older): its input slots are the outputs.</summary>
        Master,
        /// <summary>A node reading a blackboard property.</summary>
        Property,
        /// <summary>A node switching on a shader keyword.</summary>
        Keyword,
        /// <summary>A node using a sub-graph asset.</summary>
        SubGraph,
        /// <summary>The output node of a sub-graph.</summary>
        SubGraphOutput,
    }
}
