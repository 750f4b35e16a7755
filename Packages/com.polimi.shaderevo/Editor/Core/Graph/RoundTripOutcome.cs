#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>What a read-and-write of a file gave.</summary>
    public enum RoundTripOutcome
    {
        /// <summary>The written bytes equal the file's.</summary>
        Identical,
        /// <summary>The file was read but writes back differently.</summary>
        Changed,
        /// <summary>The file could not be read.</summary>
        Unreadable,
    }
}
