#nullable enable
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Where a node an operator adds goes: left of the node it feeds, moved down until it overlaps no
    /// other node, so graphs opened in Shader Graph stay readable. Sizes are not stored reliably in
    /// files (often 0), so every node counts as a typical node's footprint.
    /// </summary>
    public static class NodeLayout
    {
        private const float Width = 220, Height = 180, Gap = 40;

        /// <summary>A free position left of <paramref name="consumer"/>.</summary>
        public static (float X, float Y) LeftOf(GraphDocument document, GraphNode consumer)
        {
            var (cx, cy) = consumer.Position;
            float x = cx - Width - Gap, y = cy;
            while (Overlaps(document, x, y)) y += Height + Gap / 2;
            return (x, y);
        }

        private static bool Overlaps(GraphDocument document, float x, float y)
        {
            foreach (var node in document.Nodes)
            {
                if (node.Kind == NodeKind.Block) continue;
                var (nx, ny) = node.Position;
                if (x < nx + Width && nx < x + Width && y < ny + Height && ny < y + Height) return true;
            }
            return false;
        }
    }
}
