#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>Small graph edits and facts several operators share.</summary>
    internal static class GraphEdits
    {
        /// <summary>Math nodes that turn ordinary inputs into NaN or infinity, which shows as black or flicker.</summary>
        public static readonly HashSet<string> NaNProne = new HashSet<string>(StringComparer.Ordinal)
        {
            "SquareRootNode", "ReciprocalSquareRootNode", "ArcsineNode", "ArccosineNode", "HyperbolicCosineNode", "HyperbolicSineNode",
            "TangentNode", "PowerNode", "DivideNode", "ModuloNode", "ReciprocalNode", "LogNode", "ExponentialNode", "NormalizeNode",
        };

        /// <summary>Removes the nodes of <paramref name="candidates"/> that feed no edge any more, repeatedly up the tree; returns how many.</summary>
        public static int RemoveOrphans(GraphDocument document, HashSet<string> candidates)
        {
            int removed = 0;
            while (true)
            {
                var feeding = new HashSet<string>(document.Edges.Select(e => e.Output.NodeId), StringComparer.Ordinal);
                var orphans = document.Nodes.Where(n => candidates.Contains(n.Id) && n.Kind != NodeKind.Block && !feeding.Contains(n.Id)
                    && n.Slots.Any(s => s.Direction == SlotDirection.Output)).ToList();
                if (orphans.Count == 0) return removed;
                foreach (var orphan in orphans) document.RemoveNode(orphan);
                removed += orphans.Count;
            }
        }

        /// <summary>
        /// A working copy of <paramref name="document"/> whose new ids come from <paramref name="random"/>,
        /// and whose nodes added later take <paramref name="document"/>'s shapes (<see cref="DocumentShape.Share"/>).
        /// The copy of a graph older than Shader Graph 14 is written as Unity 2022.3 re-saves it
        /// (<see cref="UnityResave"/>), so offspring never mix two versions' shapes; the graph itself is untouched.
        /// </summary>
        public static GraphDocument Copy(GraphDocument document, Random random)
        {
            var copy = document.Copy();
            copy.Ids = new SeededIdSource(random);
            if (document.Format == DocumentFormat.MultiJson && UnityResave.PredatesShaderGraph14(document))
            {
                UnityResave.Apply(copy, NodeCatalog.Default);
                DocumentShape.Of(copy); // learnt now, before edits remove nodes
            }
            else DocumentShape.Share(document, copy);
            return copy;
        }
    }
}
