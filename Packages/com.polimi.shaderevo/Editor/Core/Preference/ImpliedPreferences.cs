#nullable enable
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// The pairwise preferences a session's screens imply, in a fixed order (screen by screen; on each, the new
    /// thumbs up, the new thumbs down, then the picks, each in tile order): a new thumbs up beats every tile
    /// not voted up; every tile not voted down beats a new thumbs down; a pick (a chosen parent, a save, a
    /// "more like this") beats every tile of its screen not picked. Derived from what a session keeps, so
    /// reopening or undoing a session gives the same preferences.
    /// </summary>
    public static class ImpliedPreferences
    {
        /// <summary>The preferences <paramref name="screens"/> imply, oldest screen first.</summary>
        public static IReadOnlyList<PairwisePreference> Of(IEnumerable<ScreenRecord> screens) => screens.SelectMany(Of).ToList();

        /// <summary>The preferences one screen implies.</summary>
        public static IReadOnlyList<PairwisePreference> Of(ScreenRecord screen)
        {
            var preferences = new List<PairwisePreference>();
            var tiles = screen.Tiles;
            foreach (var up in tiles.Where(t => t.NewUp))
                foreach (var other in tiles.Where(t => t.Ups == 0))
                    preferences.Add(new PairwisePreference(up.Id, other.Id, screen.Step, PreferenceReason.Up));
            foreach (var down in tiles.Where(t => t.NewDown))
                foreach (var other in tiles.Where(t => t.Downs == 0))
                    preferences.Add(new PairwisePreference(other.Id, down.Id, screen.Step, PreferenceReason.Down));
            var picked = new HashSet<int>(screen.Picks.Select(p => p.Id));
            var seen = new HashSet<(int, PreferenceReason)>();
            foreach (var (id, reason) in screen.Picks)
            {
                // A pick of a tile not on the screen says nothing of it; the same pick twice says it once.
                if (!tiles.Any(t => t.Id == id) || !seen.Add((id, reason))) continue;
                foreach (var other in tiles.Where(t => !picked.Contains(t.Id)))
                    preferences.Add(new PairwisePreference(id, other.Id, screen.Step, reason));
            }
            return preferences;
        }
    }
}
