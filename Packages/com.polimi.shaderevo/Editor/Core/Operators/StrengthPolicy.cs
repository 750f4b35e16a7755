#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>What each <see cref="MutationStrength"/> allows.</summary>
    public static class StrengthPolicy
    {
        private static readonly string[] LowBlocks =
        {
            "SurfaceDescription.Smoothness", "SurfaceDescription.Metallic", "SurfaceDescription.Specular", "SurfaceDescription.Occlusion",
            "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };

        private static readonly string[] MediumBlocks = { "SurfaceDescription.Emission" };

        private static readonly string[] HighBlocks =
        {
            "SurfaceDescription.BaseColor", "SurfaceDescription.NormalTS", "SurfaceDescription.NormalOS", "SurfaceDescription.NormalWS", "SurfaceDescription.BentNormal",
            "VertexDescription.Normal", "VertexDescription.Tangent", "VertexDescription.Position",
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

        /// <summary>Whether a mutation at <paramref name="strength"/> may change what feeds block <paramref name="descriptor"/>.</summary>
        public static bool MayTouch(MutationStrength strength, string descriptor)
        {
            if (Array.IndexOf(LowBlocks, descriptor) >= 0) return true;
            if (strength >= MutationStrength.Medium && Array.IndexOf(MediumBlocks, descriptor) >= 0) return true;
            return strength == MutationStrength.High && Array.IndexOf(HighBlocks, descriptor) >= 0;
        }

        /// <summary>The standard deviation of a perturbation, as a fraction of the value's range.</summary>
        public static double StepFraction(MutationStrength strength) => strength switch
        {
            MutationStrength.Low => 0.05,
            MutationStrength.Medium => 0.15,
            _ => 0.35,
        };

        /// <summary>The blocks a strength may touch, for messages and tests.</summary>
        public static IReadOnlyList<string> Blocks(MutationStrength strength)
        {
            var blocks = new List<string>(LowBlocks);
            if (strength >= MutationStrength.Medium) blocks.AddRange(MediumBlocks);
            if (strength == MutationStrength.High) blocks.AddRange(HighBlocks);
            return blocks;
        }
    }
}
