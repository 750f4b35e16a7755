#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// The latest serialization version (<c>m_SGVersion</c>) of each Shader Graph type that has one,
    /// as Shader Graph 14 (Unity 2022.3) writes new objects: a new object gets its type's
    /// <c>latestVersion</c> in the <c>JsonObject</c> constructor (read in Shader Graph 14.0.10, URP
    /// 14.0.11 and HDRP 13/17, which agree; every type not listed is 0). Writing an older version would make
    /// Unity run that type's upgrade on load, which changes meaning (noise hashes, swizzle masks,
    /// render faces), so new objects always carry these.
    /// </summary>
    public static class SgVersions
    {
        /// <summary>The version to write for a new object of <paramref name="typeName"/> (0 for types that never changed).</summary>
        public static int Latest(string typeName) => Table.TryGetValue(typeName, out int version) ? version : 0;

        private static readonly Dictionary<string, int> Table = new Dictionary<string, int>(StringComparer.Ordinal)
        {
            ["UnityEditor.ShaderGraph.GraphData"] = 3,
            ["UnityEditor.ShaderGraph.Internal.Vector1ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Internal.Vector2ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Internal.Vector3ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Internal.Vector4ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Internal.ColorShaderProperty"] = 3,
            ["UnityEditor.ShaderGraph.Matrix2ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Matrix3ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.Matrix4ShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.SamplerStateShaderProperty"] = 1,
            ["UnityEditor.ShaderGraph.ShaderKeyword"] = 1,
            ["UnityEditor.ShaderGraph.ColorNode"] = 1,
            ["UnityEditor.ShaderGraph.PositionNode"] = 1,
            ["UnityEditor.ShaderGraph.ViewDirectionNode"] = 1,
            ["UnityEditor.ShaderGraph.SampleGradient"] = 1,
            ["UnityEditor.ShaderGraph.SwizzleNode"] = 1,
            ["UnityEditor.ShaderGraph.CustomFunctionNode"] = 1,
            ["UnityEditor.ShaderGraph.TransformNode"] = 2,
            ["UnityEditor.ShaderGraph.NoiseNode"] = 1,
            ["UnityEditor.ShaderGraph.GradientNoiseNode"] = 1,
            ["UnityEditor.ShaderGraph.VoronoiNode"] = 1,
            ["UnityEditor.ShaderGraph.NoiseSineWaveNode"] = 1,
            ["UnityEditor.ShaderGraph.ProceduralVirtualTextureNode"] = 1,
            ["UnityEditor.Rendering.HighDefinition.DiffusionProfileShaderProperty"] = 1,
            ["UnityEditor.Rendering.Universal.ShaderGraph.UniversalTarget"] = 1,
            ["UnityEditor.Rendering.Universal.ShaderGraph.UniversalLitSubTarget"] = 2,
            ["UnityEditor.Rendering.Universal.ShaderGraph.UniversalUnlitSubTarget"] = 2,
            ["UnityEditor.Rendering.BuiltIn.ShaderGraph.BuiltInTarget"] = 2,
        };
    }
}
