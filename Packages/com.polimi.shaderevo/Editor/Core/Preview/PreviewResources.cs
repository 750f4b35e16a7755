#nullable enable
namespace Polimi.ShaderEvo.Core.Preview
{
    /// <summary>
    /// What a graph refers to outside itself: textures and sub-graphs, found by GUID. The preview
    /// uses Unity's defaults when an image is not available.
    /// </summary>
    public class PreviewResources
    {
        /// <summary>No textures or sub-graphs: every texture is its property's default.</summary>
        public static readonly PreviewResources None = new PreviewResources();
    }
}
