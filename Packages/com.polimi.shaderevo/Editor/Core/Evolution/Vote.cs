#nullable enable
namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>What a user says of an individual.</summary>
    public enum Vote
    {
        /// <summary>Thumbs up: the score rises by one.</summary>
        Up,

        /// <summary>Thumbs down: the score falls by one.</summary>
        Down,

        /// <summary>Forget every vote the individual had.</summary>
        Clear,
    }
}
