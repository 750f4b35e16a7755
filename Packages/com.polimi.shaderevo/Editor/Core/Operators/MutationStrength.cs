#nullable enable
namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>How far a mutation may reach: which blocks it may touch and how large its steps are.</summary>
    public enum MutationStrength
    {
        /// <summary>Smoothness, Metallic, Occlusion and Alpha only; small steps.</summary>
        Low,
        /// <summary>Adds Emission; medium steps.</summary>
        Medium,
        /// <summary>Adds Base Color, the normals and vertex Position; large steps.</summary>
        High,
    }
}
