namespace UnityEngine.Rendering
{
    public sealed class GraphicsSettings : Object
    {
        private GraphicsSettings() => throw new System.NotImplementedException();
        public static RenderPipelineAsset currentRenderPipeline => throw new System.NotImplementedException();
    }
}
