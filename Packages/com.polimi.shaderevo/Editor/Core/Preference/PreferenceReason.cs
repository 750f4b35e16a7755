#nullable enable
namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>What the user did that implies a preference (<see cref="ImpliedPreferences"/>).</summary>
    public enum PreferenceReason
    {
        /// <summary>A new thumbs up: the tile beats every tile of its screen not voted up.</summary>
        Up,

        /// <summary>A new thumbs down: every tile of its screen not voted down beats it.</summary>
        Down,

        /// <summary>Chosen as a parent: the tile beats the rest of its screen.</summary>
        Parent,

        /// <summary>Saved as an elite: the tile beats the rest of its screen.</summary>
        Save,

        /// <summary>"More like this": the tile beats the rest of its screen (the action that breeds from one tile alone).</summary>
        MoreLikeThis,
    }
}
