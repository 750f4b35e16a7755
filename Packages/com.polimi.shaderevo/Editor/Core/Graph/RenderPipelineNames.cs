#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The names of the render pipelines: for people (<c>HDRP</c>) and for options and files (<c>hdrp</c>).</summary>
    public static class RenderPipelineNames
    {
        /// <summary>URP, HDRP, Built-in, VFX, or a phrase for an unknown pipeline.</summary>
        public static string Display(RenderPipeline pipeline) => pipeline switch
        {
            RenderPipeline.Universal => "URP",
            RenderPipeline.HighDefinition => "HDRP",
            RenderPipeline.BuiltIn => "Built-in",
            RenderPipeline.VisualEffect => "VFX",
            _ => "pipeline not fixed by the file",
        };

        /// <summary>urp, hdrp or builtin: the pipelines new graphs can target, as options and session files spell them.</summary>
        public static string Key(RenderPipeline pipeline) =>
            pipeline == RenderPipeline.HighDefinition ? "hdrp" : pipeline == RenderPipeline.BuiltIn ? "builtin" : "urp";

        /// <summary>The pipeline spelled <paramref name="key"/> (urp, hdrp or builtin), or null.</summary>
        public static RenderPipeline? FromKey(string key) => key switch
        {
            "urp" => RenderPipeline.Universal,
            "hdrp" => RenderPipeline.HighDefinition,
            "builtin" => RenderPipeline.BuiltIn,
            _ => (RenderPipeline?)null,
        };
    }
}
