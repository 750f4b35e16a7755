#nullable enable
namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>The value type a slot class declares (Unity's <c>SlotValueType</c>).</summary>
    public enum SlotValueType
    {
        /// <summary>A slot class ShaderEvo does not know (a pipeline's or a custom one); not checked.</summary>
        Unknown,
        /// <summary>Vector or matrix, resolved from the inputs (Multiply).</summary>
        Dynamic,
        /// <summary>A vector of 1 to 4 components, resolved from the inputs.</summary>
        DynamicVector,
        /// <summary>A matrix of 2 to 4 rows, resolved from the inputs.</summary>
        DynamicMatrix,
        /// <summary>A float.</summary>
        Vector1,
        /// <summary>A 2-component vector.</summary>
        Vector2,
        /// <summary>A 3-component vector (colors, positions, normals included).</summary>
        Vector3,
        /// <summary>A 4-component vector.</summary>
        Vector4,
        /// <summary>A boolean.</summary>
        Boolean,
        /// <summary>2x2 matrix.</summary>
        Matrix2,
        /// <summary>3x3 matrix.</summary>
        Matrix3,
        /// <summary>4x4 matrix.</summary>
        Matrix4,
        /// <summary>A 2D texture.</summary>
        Texture2D,
        /// <summary>A 2D texture array.</summary>
        Texture2DArray,
        /// <summary>A 3D texture.</summary>
        Texture3D,
        /// <summary>A cubemap.</summary>
        Cubemap,
        /// <summary>A sampler state.</summary>
        SamplerState,
        /// <summary>A gradient.</summary>
        Gradient,
        /// <summary>A virtual texture.</summary>
        VirtualTexture,
        /// <summary>Whether a property input is connected (Branch On Input Connection).</summary>
        PropertyConnectionState,
    }
}
