#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// An active target of a shader graph (Shader Graph 10+): the render pipeline it compiles for,
    /// with its sub-target (which decides lit or unlit) and its data objects.
    /// </summary>
    public sealed class GraphTarget : GraphObject
    {
        private readonly List<GraphObject> datas = new List<GraphObject>();

        internal GraphTarget(GraphDocument document, JsonObject json, string id, string typeName)
            : base(document, json, id, typeName)
        {
            Pipeline = PipelineOf(typeName);
        }

        /// <summary>The render pipeline.</summary>
        public RenderPipeline Pipeline { get; }

        /// <summary>The active sub-target (<c>m_ActiveSubTarget</c>), or null.</summary>
        public GraphObject? SubTarget { get; internal set; }

        /// <summary>The target's data objects (<c>m_Datas</c>, HDRP's system, builtin, lighting data).</summary>
        public IReadOnlyList<GraphObject> Datas => datas;

        /// <summary>Lit or unlit, from the sub-target's type.</summary>
        public ShadingModel Shading => SubTarget == null ? ShadingModel.Other : ShadingOf(SubTarget.ShortTypeName);

        internal void AddData(GraphObject data) => datas.Add(data);

        internal static RenderPipeline PipelineOf(string typeName)
        {
            if (typeName.StartsWith("UnityEditor.Rendering.Universal.", StringComparison.Ordinal)) return RenderPipeline.Universal;
            if (typeName.StartsWith("UnityEditor.Rendering.HighDefinition.", StringComparison.Ordinal)) return RenderPipeline.HighDefinition;
            if (typeName.StartsWith("UnityEditor.Rendering.BuiltIn.", StringComparison.Ordinal)) return RenderPipeline.BuiltIn;
            if (typeName.StartsWith("UnityEditor.VFX.", StringComparison.Ordinal) || typeName == "UnityEditor.ShaderGraph.VFXTarget") return RenderPipeline.VisualEffect;
            return RenderPipeline.Unknown;
        }

        /// <summary>Lit or unlit from a sub-target's or legacy master node's short type name.</summary>
        public static ShadingModel ShadingOf(string shortTypeName)
        {
            // Fullscreen passes output their color as is: unlit.
            if (shortTypeName.IndexOf("Unlit", StringComparison.Ordinal) >= 0 || shortTypeName.IndexOf("Fullscreen", StringComparison.OrdinalIgnoreCase) >= 0)
                return ShadingModel.Unlit;
            foreach (var other in NeitherLitNorUnlit)
                if (shortTypeName.IndexOf(other, StringComparison.Ordinal) >= 0) return ShadingModel.Other;
            foreach (var lit in LitModels)
                if (shortTypeName.IndexOf(lit, StringComparison.Ordinal) >= 0) return ShadingModel.Lit;
            return ShadingModel.Other;
        }

        private static readonly string[] NeitherLitNorUnlit = { "Decal", "Canvas", "Vfx", "VFX", "CustomRenderTexture" };

        // Lit sub-targets and master nodes: URP/Built-in Lit, sprite lit, PBR and the HDRP lit models.
        private static readonly string[] LitModels = { "Lit", "PBR", "Fabric", "Hair", "Eye", "Water", "SixWay" };
    }
}
