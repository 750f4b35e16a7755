#nullable enable
namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>How much the look may change; <see cref="StrengthPolicy"/> says what each level allows where.</summary>
    public enum MutationStrength
    {
        /// <summary>Constants and presets move by small steps everywhere; the low-impact blocks change more.</summary>
        Low,
        /// <summary>Adds node replacement, noise swaps and animation everywhere, and structural changes on Emission and the low-impact blocks; moderate steps.</summary>
        Medium,
        /// <summary>Every mutation on every block, growing and shrinking subtrees included; large steps.</summary>
        High,
    }
}
