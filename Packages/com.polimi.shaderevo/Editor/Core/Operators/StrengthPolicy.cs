#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// What each <see cref="MutationStrength"/> allows on what feeds each kind of block, and how far
    /// constants move there (the standard deviation of a step, as a fraction of the value's range).
    /// Every strength changes something anywhere in the graph; higher ones reach further. The paper's
    /// intent: the crucial blocks (Base Color, normals, vertex) change structurally only at high.
    /// </summary>
    public static class StrengthPolicy
    {
        private const MutationKind Constant = MutationKind.Constant, Preset = MutationKind.Preset, Replace = MutationKind.Replace,
            SwapNoise = MutationKind.SwapNoise, Animate = MutationKind.Animate, Grow = MutationKind.Grow, Shrink = MutationKind.Shrink;

        private static readonly MutationKind[] Gentle = { Constant, Preset };
        private static readonly MutationKind[] Lively = { Constant, Preset, Replace, SwapNoise, Animate };
        private static readonly MutationKind[] Structural = { Constant, Preset, Replace, SwapNoise, Animate, Grow, Shrink };

        // The policy, one row per strength: for each impact (low, Emission, crucial) the kinds allowed and the step.
        private static readonly Dictionary<MutationStrength, (MutationKind[] Kinds, double Step)[]> Table =
            new Dictionary<MutationStrength, (MutationKind[], double)[]>
            {
                //                             low-impact blocks     Emission             crucial blocks
                [MutationStrength.Low] = new[] { (Lively, 0.10), (Gentle, 0.03), (Gentle, 0.03) },
                [MutationStrength.Medium] = new[] { (Structural, 0.15), (Structural, 0.12), (Lively, 0.12) },
                [MutationStrength.High] = new[] { (Structural, 0.30), (Structural, 0.30), (Structural, 0.30) },
            };

        private static readonly HashSet<string> LowImpactBlocks = new HashSet<string>(StringComparer.Ordinal)
        {
            "SurfaceDescription.Smoothness", "SurfaceDescription.Metallic", "SurfaceDescription.Specular", "SurfaceDescription.Occlusion",
            "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };

        /// <summary>low, medium or high, as options and session files spell them.</summary>
        public static string Name(MutationStrength strength) => strength.ToString().ToLowerInvariant();

        /// <summary>The strength spelled <paramref name="name"/> (low, medium or high), or null.</summary>
        public static MutationStrength? FromName(string name) => name switch
        {
            "low" => MutationStrength.Low,
            "medium" => MutationStrength.Medium,
            "high" => MutationStrength.High,
            _ => (MutationStrength?)null,
        };

        /// <summary>The impact of the block <paramref name="descriptor"/> (<c>SurfaceDescription.Metallic</c>); unknown blocks count as crucial.</summary>
        private static BlockImpact ImpactOf(string descriptor) =>
            LowImpactBlocks.Contains(descriptor) ? BlockImpact.Low : descriptor == "SurfaceDescription.Emission" ? BlockImpact.Emission : BlockImpact.Crucial;

        /// <summary>Whether a mutation of <paramref name="kind"/> at <paramref name="strength"/> may change what feeds <paramref name="block"/>.</summary>
        public static bool Allows(MutationStrength strength, MutationKind kind, OutputBlock block) =>
            Array.IndexOf(Row(strength, block).Kinds, kind) >= 0;

        /// <summary>The standard deviation of a constant's step in what feeds <paramref name="block"/>, as a fraction of the value's range.</summary>
        public static double StepFraction(MutationStrength strength, OutputBlock block) => Row(strength, block).Step;

        private static (MutationKind[] Kinds, double Step) Row(MutationStrength strength, OutputBlock block) => Table[strength][(int)ImpactOf(block.Name)];
    }
}
