#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Grows random subtrees of stock nodes into an input: a node whose output the input accepts
    /// (type and stage), and, with a chance that falls with depth, further subtrees into its inputs.
    /// The palette is the catalog's math, procedural, UV, channel, basic and geometry input and
    /// artistic adjustment nodes whose slots all carry vectors or floats.
    /// </summary>
    public sealed class SubtreeGrower
    {
        private static readonly string[] Categories =
        {
            "Math/Basic", "Math/Trigonometry", "Math/Range", "Math/Round", "Math/Interpolation", "Math/Wave", "Math/Vector", "Math/Advanced",
            "Procedural/Noise", "Procedural/Shape", "Procedural", "UV", "Channel", "Input/Basic", "Input/Geometry", "Artistic/Adjustment", "Artistic/Blend",
        };

        private readonly List<NodeDefinition> palette;

        /// <summary>A grower drawing from <paramref name="catalog"/>.</summary>
        public SubtreeGrower(NodeCatalog catalog)
        {
            palette = catalog.Nodes.Where(d => Array.IndexOf(Categories, d.Category) >= 0 && !GraphEdits.NaNProne.Contains(d.ShortTypeName)
                && d.Slots.All(s => SlotTypes.IsVectorLike(s.ValueType) || s.ValueType == SlotValueType.Dynamic)
                && d.Slots.Any(s => s.Direction == SlotDirection.Output)).ToList();
        }

        /// <summary>The node types subtrees are grown from.</summary>
        public IReadOnlyList<NodeDefinition> Palette => palette;

        /// <summary>
        /// Grows a subtree of at most <paramref name="depth"/> levels into <paramref name="input"/>; returns
        /// the nodes added (empty when nothing fits after a few draws).
        /// </summary>
        public List<GraphNode> Grow(GraphDocument document, GraphSlot input, int depth, Random random)
        {
            var added = new List<GraphNode>();
            GrowInto(document, input, depth, random, added);
            return added;
        }

        private void GrowInto(GraphDocument document, GraphSlot input, int depth, Random random, List<GraphNode> added)
        {
            for (int attempt = 0; attempt < 6; attempt++)
            {
                var definition = palette[random.Next(palette.Count)];
                var (x, y) = NodeLayout.LeftOf(document, input.Node);
                var node = NodeFactory.Create(document, definition, x, y);
                var outputs = node.Slots.Where(s => s.Direction == SlotDirection.Output && ConnectionRules.CanConnect(document, s, input)).ToList();
                if (outputs.Count == 0)
                {
                    document.RemoveNode(node);
                    continue;
                }
                document.Connect(outputs[random.Next(outputs.Count)], input);
                added.Add(node);
                if (depth <= 1) return;
                foreach (var slot in node.Slots.Where(s => s.Direction == SlotDirection.Input).ToList())
                    if (random.NextDouble() < 0.35) GrowInto(document, slot, depth - 1, random, added);
                return;
            }
        }
    }
}
