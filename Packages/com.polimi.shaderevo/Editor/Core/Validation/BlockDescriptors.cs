#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// The master-stack blocks each known sub-target uses (URP and Built-in, Shader Graph 14). A block
    /// no active target uses stays in the file as an inactive block; an edge into it has no effect.
    /// URP decal blocks are not listed: decal graphs count as unknown.
    /// Vertex custom interpolators (any other <c>VertexDescription.</c> name) are always usable.
    /// </summary>
    public static class BlockDescriptors
    {
        private static readonly string[] UnlitSurface = { "SurfaceDescription.BaseColor", "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold" };

        private static readonly string[] LitSurface =
        {
            "SurfaceDescription.BaseColor", "SurfaceDescription.NormalTS", "SurfaceDescription.NormalOS", "SurfaceDescription.NormalWS",
            "SurfaceDescription.Metallic", "SurfaceDescription.Specular", "SurfaceDescription.Smoothness", "SurfaceDescription.Emission",
            "SurfaceDescription.Occlusion", "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };

        private static readonly Dictionary<string, string[]> BySubTarget = new Dictionary<string, string[]>(StringComparer.Ordinal)
        {
            ["UniversalLitSubTarget"] = Concat(LitSurface, "SurfaceDescription.CoatMask", "SurfaceDescription.CoatSmoothness"),
            ["UniversalUnlitSubTarget"] = UnlitSurface,
            ["UniversalSpriteLitSubTarget"] = Concat(UnlitSurface, "SurfaceDescription.SpriteColor", "SurfaceDescription.SpriteMask", "SurfaceDescription.NormalTS"),
            ["UniversalSpriteUnlitSubTarget"] = Concat(UnlitSurface, "SurfaceDescription.SpriteColor"),
            ["UniversalSpriteCustomLitSubTarget"] = Concat(UnlitSurface, "SurfaceDescription.SpriteColor", "SurfaceDescription.SpriteMask", "SurfaceDescription.NormalTS"),
            ["UniversalFullscreenSubTarget"] = UnlitSurface,
            ["BuiltInLitSubTarget"] = LitSurface,
            ["BuiltInUnlitSubTarget"] = UnlitSurface,
        };

        /// <summary>
        /// Whether some active target's sub-target uses block <paramref name="descriptor"/>; null when
        /// a target's blocks are not known here (HDRP, VFX, decals, custom targets).
        /// </summary>
        public static bool? IsUsed(GraphDocument document, string descriptor)
        {
            if (descriptor.StartsWith("VertexDescription.", StringComparison.Ordinal)) return true;
            bool anyKnown = false;
            foreach (var target in document.Targets)
            {
                if (target.SubTarget == null || !BySubTarget.TryGetValue(target.SubTarget.ShortTypeName, out var blocks)) return null;
                anyKnown = true;
                if (Array.IndexOf(blocks, descriptor) >= 0) return true;
            }
            return anyKnown ? false : (bool?)null;
        }

        /// <summary>
        /// Whether the pipeline of every active target lacks block <paramref name="descriptor"/>
        /// altogether (no sub-target of it uses it, e.g. an HDRP block in a URP-only graph); false
        /// when a target's pipeline is not known here.
        /// </summary>
        public static bool IsForeign(GraphDocument document, string descriptor)
        {
            if (descriptor.StartsWith("VertexDescription.", StringComparison.Ordinal) || document.Targets.Count == 0) return false;
            foreach (var target in document.Targets)
            {
                // Sub-targets not listed here (decals, Unity China's extra ones) may have any block.
                if (target.SubTarget == null || !BySubTarget.ContainsKey(target.SubTarget.ShortTypeName)) return false;
                string prefix = target.Pipeline == RenderPipeline.Universal ? "Universal" : "BuiltIn";
                foreach (var entry in BySubTarget)
                    if (entry.Key.StartsWith(prefix, StringComparison.Ordinal) && Array.IndexOf(entry.Value, descriptor) >= 0) return false;
            }
            return true;
        }

        private static string[] Concat(string[] first, params string[] more)
        {
            var all = new string[first.Length + more.Length];
            first.CopyTo(all, 0);
            more.CopyTo(all, first.Length);
            return all;
        }
    }
}
