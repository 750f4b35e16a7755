#nullable enable
namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>How much a block shapes the look, which decides what each strength may do to what feeds it.</summary>
    internal enum BlockImpact
    {
        /// <summary>Smoothness, Metallic, Specular, Occlusion, Alpha, Alpha Clip: small effects on the picture.</summary>
        Low,
        /// <summary>Emission.</summary>
        Emission,
        /// <summary>Base Color, the normals, the vertex blocks and every other block: what the picture is made of.</summary>
        Crucial,
    }
}
