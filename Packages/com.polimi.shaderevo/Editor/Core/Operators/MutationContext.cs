#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>What a mutation works on: the graph, its genome, the catalog, the strength and the one seeded RNG.</summary>
    public sealed class MutationContext
    {
        /// <summary>A context for mutating <paramref name="document"/>.</summary>
        public MutationContext(GraphDocument document, NodeCatalog catalog, MutationStrength strength, Random random)
        {
            Document = document;
            Catalog = catalog;
            Strength = strength;
            Random = random;
            Genome = new GenomeView(document);
        }

        /// <summary>The graph being changed.</summary>
        public GraphDocument Document { get; }

        /// <summary>The node catalog.</summary>
        public NodeCatalog Catalog { get; }

        /// <summary>How far mutations may reach.</summary>
        public MutationStrength Strength { get; }

        /// <summary>Every random choice is drawn from here.</summary>
        public Random Random { get; }

        /// <summary>The genome, as it was when the context was made.</summary>
        public GenomeView Genome { get; }

        /// <summary>The blocks the strength allows, in stack order.</summary>
        public IReadOnlyList<OutputBlock> TouchableBlocks => touchableBlocks ??= Genome.Blocks.Where(b => StrengthPolicy.MayTouch(Strength, b.Name)).ToList();

        /// <summary>The nodes feeding only blocks the strength allows (a node shared with a forbidden block is left alone).</summary>
        public IReadOnlyList<GraphNode> TouchableNodes
        {
            get
            {
                if (touchableNodes != null) return touchableNodes;
                var result = new List<GraphNode>();
                var seen = new HashSet<GraphNode>();
                foreach (var block in TouchableBlocks)
                    foreach (var node in Genome.Subtree(block))
                        if (seen.Add(node) && Genome.BlocksFedBy(node).All(b => StrengthPolicy.MayTouch(Strength, b.Name))) result.Add(node);
                return touchableNodes = result;
            }
        }

        // Computed once: a context serves one mutation, made before the graph is changed.
        private IReadOnlyList<OutputBlock>? touchableBlocks;
        private IReadOnlyList<GraphNode>? touchableNodes;

        /// <summary>One of <paramref name="items"/>, drawn uniformly; null when there is none.</summary>
        public T? Pick<T>(IReadOnlyList<T> items) where T : class => items.Count == 0 ? null : items[Random.Next(items.Count)];
    }
}
