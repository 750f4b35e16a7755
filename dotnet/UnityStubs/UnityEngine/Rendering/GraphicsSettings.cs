namespace UnityEngine.Rendering
{
    public sealed class GraphicsSettings : Object
    {
        public static RenderPipelineAsset currentRenderPipeline => throw new System.NotImplementedException();
    }
}
