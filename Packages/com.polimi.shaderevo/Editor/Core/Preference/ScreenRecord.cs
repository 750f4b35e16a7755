#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// One screen of a session as the user left it: the tiles (the members after a step, in order) with their
    /// votes, and the tiles the user picked on it (the parents chosen for the next step, saves, "more like this").
    /// </summary>
    public sealed class ScreenRecord
    {
        /// <summary>The screen after step <paramref name="step"/> (0: the first population).</summary>
        public ScreenRecord(int step, IReadOnlyList<ScreenTile> tiles, IReadOnlyList<(int Id, PreferenceReason Reason)>? picks = null)
        {
            Step = step;
            Tiles = tiles ?? throw new ArgumentNullException(nameof(tiles));
            Picks = picks ?? Array.Empty<(int, PreferenceReason)>();
        }

        /// <summary>The step the screen followed.</summary>
        public int Step { get; }

        /// <summary>Its tiles, in the order shown.</summary>
        public IReadOnlyList<ScreenTile> Tiles { get; }

        /// <summary>The tiles picked on it, and how, in the order picked.</summary>
        public IReadOnlyList<(int Id, PreferenceReason Reason)> Picks { get; }

        /// <summary>This screen with <paramref name="more"/> picked too.</summary>
        public ScreenRecord WithPicks(IEnumerable<(int Id, PreferenceReason Reason)> more) => new ScreenRecord(Step, Tiles, Picks.Concat(more).ToList());
    }
}
