#nullable enable
namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>One preference a screen implies: the user liked <see cref="Winner"/> better than <see cref="Loser"/>.</summary>
    public sealed class PairwisePreference
    {
        /// <summary>Individual <paramref name="winner"/> beats <paramref name="loser"/> on screen <paramref name="screen"/>, because of <paramref name="reason"/>.</summary>
        public PairwisePreference(int winner, int loser, int screen, PreferenceReason reason)
        {
            Winner = winner;
            Loser = loser;
            Screen = screen;
            Reason = reason;
        }

        /// <summary>The id of the individual preferred.</summary>
        public int Winner { get; }

        /// <summary>The id of the individual it was preferred to.</summary>
        public int Loser { get; }

        /// <summary>The step whose screen showed both (0: the first population's).</summary>
        public int Screen { get; }

        /// <summary>What the user did.</summary>
        public PreferenceReason Reason { get; }

        /// <inheritdoc />
        public override string ToString() => $"#{Winner} > #{Loser} (screen {Screen}, {Reason})";
    }
}
