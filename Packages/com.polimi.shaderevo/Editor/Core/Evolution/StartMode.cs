#nullable enable
namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>How a session's first population is made.</summary>
    public enum StartMode
    {
        /// <summary>From seed graphs: each seed unchanged, the rest mutated variants of them.</summary>
        Seeded,

        /// <summary>Random graphs.</summary>
        Random,
    }
}
