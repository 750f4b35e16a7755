#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// What a mutation works on: the graph, its genome, the catalog, the strength, the user's block
    /// locks and the one seeded RNG; and, from the <see cref="StrengthPolicy"/> and the locks, which
    /// blocks and nodes a mutation of each kind may change.
    /// </summary>
    public sealed class MutationContext
    {
        private readonly Dictionary<MutationKind, IReadOnlyList<OutputBlock>> blocks = new Dictionary<MutationKind, IReadOnlyList<OutputBlock>>();
        private readonly Dictionary<MutationKind, IReadOnlyList<GraphNode>> nodes = new Dictionary<MutationKind, IReadOnlyList<GraphNode>>();

        /// <summary>A context for mutating <paramref name="document"/>; nothing feeding a block of <paramref name="locks"/> changes.</summary>
        public MutationContext(GraphDocument document, NodeCatalog catalog, MutationStrength strength, Random random, BlockLocks? locks = null)
        {
            Document = document;
            Catalog = catalog;
            Strength = strength;
            Random = random;
            Locks = locks ?? BlockLocks.None;
            Genome = new GenomeView(document);
        }

        /// <summary>The graph being changed.</summary>
        public GraphDocument Document { get; }

        /// <summary>The node catalog.</summary>
        public NodeCatalog Catalog { get; }

        /// <summary>How much the look may change.</summary>
        public MutationStrength Strength { get; }

        /// <summary>The blocks whose inputs must not change.</summary>
        public BlockLocks Locks { get; }

        /// <summary>Every random choice is drawn from here.</summary>
        public Random Random { get; }

        /// <summary>The genome, as it was when the context was made.</summary>
        public GenomeView Genome { get; }

        /// <summary>The unlocked blocks on which the strength allows <paramref name="kind"/>, in stack order.</summary>
        public IReadOnlyList<OutputBlock> Blocks(MutationKind kind)
        {
            // Computed once per kind: a context serves one mutation, made before the graph is changed.
            if (!blocks.TryGetValue(kind, out var result))
                blocks[kind] = result = Genome.Blocks.Where(b => MayChange(b, kind)).ToList();
            return result;
        }

        /// <summary>
        /// The nodes a mutation of <paramref name="kind"/> may change: those feeding only unlocked blocks
        /// on which the strength allows it (a node shared with any other block is left alone).
        /// </summary>
        public IReadOnlyList<GraphNode> Nodes(MutationKind kind)
        {
            if (nodes.TryGetValue(kind, out var cached)) return cached;
            var result = new List<GraphNode>();
            var seen = new HashSet<GraphNode>();
            foreach (var block in Blocks(kind))
                foreach (var node in Genome.Subtree(block))
                    if (seen.Add(node) && Genome.BlocksFedBy(node).All(b => MayChange(b, kind))) result.Add(node);
            nodes[kind] = result;
            return result;
        }

        /// <summary>How far a constant of <paramref name="node"/> (a block, or a node feeding blocks) moves: the smallest step of the blocks it feeds.</summary>
        public double StepFraction(GraphNode node)
        {
            var fed = node.Kind == NodeKind.Block ? Genome.Blocks.Where(b => b.Node == node).ToList() : Genome.BlocksFedBy(node);
            return fed.Count == 0 ? 0 : fed.Min(b => StrengthPolicy.StepFraction(Strength, b));
        }

        /// <summary>One of <paramref name="items"/>, drawn uniformly; null when there is none.</summary>
        public T? Pick<T>(IReadOnlyList<T> items) where T : class => items.Count == 0 ? null : items[Random.Next(items.Count)];

        private bool MayChange(OutputBlock block, MutationKind kind) => !Locks.IsLocked(block) && StrengthPolicy.Allows(Strength, kind, block);
    }
}
