#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The vertex or fragment context of the master stack (Shader Graph 10+): the block nodes in display order.</summary>
    public sealed class GraphContext
    {
        private readonly List<GraphNode> blocks = new List<GraphNode>();

        internal GraphContext(ShaderStage stage, JsonObject json)
        {
            Stage = stage;
            Json = json;
        }

        /// <summary>Which stage.</summary>
        public ShaderStage Stage { get; }

        /// <summary>The context's JSON (<c>m_VertexContext</c> or <c>m_FragmentContext</c> of the graph).</summary>
        public JsonObject Json { get; }

        /// <summary>The blocks in the order the stack shows them.</summary>
        public IReadOnlyList<GraphNode> Blocks => blocks;

        internal void AddBlock(GraphNode block) => blocks.Add(block);

        internal bool RemoveBlock(GraphNode block) => blocks.Remove(block);
    }
}
