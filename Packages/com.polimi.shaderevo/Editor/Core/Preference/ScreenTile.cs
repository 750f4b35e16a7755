#nullable enable
namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>One tile of a screen as the user left it: its votes, and those it came onto the screen with.</summary>
    public sealed class ScreenTile
    {
        /// <summary>Individual <paramref name="id"/>, with <paramref name="ups"/> and <paramref name="downs"/> when the screen was left, and <paramref name="upsBefore"/> and <paramref name="downsBefore"/> when it appeared.</summary>
        public ScreenTile(int id, int ups, int downs, int upsBefore = 0, int downsBefore = 0)
        {
            Id = id;
            Ups = ups;
            Downs = downs;
            UpsBefore = upsBefore;
            DownsBefore = downsBefore;
        }

        /// <summary>The individual's id.</summary>
        public int Id { get; }

        /// <summary>Thumbs up when the screen was left.</summary>
        public int Ups { get; }

        /// <summary>Thumbs down when the screen was left.</summary>
        public int Downs { get; }

        /// <summary>Thumbs up it came onto the screen with (from earlier screens; 0 for a new tile).</summary>
        public int UpsBefore { get; }

        /// <summary>Thumbs down it came onto the screen with.</summary>
        public int DownsBefore { get; }

        /// <summary>Whether it got a thumbs up on this screen.</summary>
        public bool NewUp => Ups > UpsBefore;

        /// <summary>Whether it got a thumbs down on this screen.</summary>
        public bool NewDown => Downs > DownsBefore;
    }
}
