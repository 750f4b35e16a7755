#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview.Kernels;

namespace Polimi.ShaderEvo.Core.Preview
{
    /// <summary>
    /// The kernel of every node type the preview evaluates, by short type name (Unity's class name),
    /// gathered from the kernel families (math, procedural, UV, artistic, input, gradient...).
    /// </summary>
    internal static class NodeKernels
    {
        private static readonly Dictionary<string, Action<KernelContext>> ByType = Build();

        /// <summary>The short type names with a kernel.</summary>
        public static IReadOnlyCollection<string> Types => ByType.Keys;

        /// <summary>The kernel for <paramref name="node"/>, or null when the preview cannot evaluate it.</summary>
        public static Action<KernelContext>? For(GraphNode node)
        {
            if (node.Kind == NodeKind.Property) return SubGraphKernels.Property;
            if (node.Kind == NodeKind.SubGraph) return SubGraphKernels.SubGraph;
            if (node.Kind == NodeKind.Keyword) return InputKernels.Keyword;
            return ByType.TryGetValue(node.ShortTypeName, out var kernel) ? kernel : null;
        }

        private static Dictionary<string, Action<KernelContext>> Build()
        {
            var kernels = new Dictionary<string, Action<KernelContext>>(StringComparer.Ordinal);
            MathKernels.Register(kernels);
            InputKernels.Register(kernels);
            ChannelKernels.Register(kernels);
            UvKernels.Register(kernels);
            ProceduralKernels.Register(kernels);
            ArtisticKernels.Register(kernels);
            SpaceKernels.Register(kernels);
            TextureKernels.Register(kernels);
            GradientKernels.Register(kernels);
            return kernels;
        }
    }
}
