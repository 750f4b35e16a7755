#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// One output of a shader graph, in either format: a block node of the master stack (its slot 0),
    /// or in legacy files an input slot of the active master node.
    /// </summary>
    public sealed class OutputBlock
    {
        internal OutputBlock(ShaderStage stage, string name, GraphNode node, GraphSlot slot)
        {
            Stage = stage;
            Name = name;
            Node = node;
            Slot = slot;
        }

        /// <summary>Vertex or fragment.</summary>
        public ShaderStage Stage { get; }

        /// <summary>The block's descriptor (<c>SurfaceDescription.BaseColor</c>), or for a legacy master node slot its shader output name (<c>Albedo</c>).</summary>
        public string Name { get; }

        /// <summary>
        /// The name without its context (<c>BaseColor</c>, <c>Position</c>, <c>NormalTS</c>): what
        /// <c>shaderevo info</c> prints and block locks name.
        /// </summary>
        public string ShortName => Name.Substring(Name.LastIndexOf('.') + 1);

        /// <summary>The block node, or the legacy master node.</summary>
        public GraphNode Node { get; }

        /// <summary>The input slot that receives the block's value.</summary>
        public GraphSlot Slot { get; }

        /// <inheritdoc />
        public override string ToString() => $"{Stage} {Name}";
    }
}
