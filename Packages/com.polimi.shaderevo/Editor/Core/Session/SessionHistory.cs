#nullable enable
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Preference;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// A session's screens as the preference model reads them (<see cref="ScreenRecord"/>), from what the session
    /// keeps: each earlier screen's members and votes from the undo snapshot of the step that followed it, the
    /// current screen's from the population; the parents the user chose for a step are picks on the screen before
    /// it, and each save a pick on the screen it was made on (the current one, if an undo has taken that screen
    /// back). Undoing a step drops its snapshot and record, so the screens are the ones the remaining steps showed.
    /// </summary>
    internal static class SessionHistory
    {
        /// <summary>The screens of <paramref name="state"/>, oldest first, the current one last.</summary>
        public static IReadOnlyList<ScreenRecord> Screens(SessionState state)
        {
            var population = state.Population;
            int current = population.Step;
            var snapshots = state.Undo.ToDictionary(u => u.Step);
            var steps = state.Steps.Where(s => s.Step > 0).ToDictionary(s => s.Step);
            var saves = population.Records.SelectMany(r => r.SavedAt.Select(step => (Step: System.Math.Min(step, current), r.Id))).ToList();
            var screens = new List<ScreenRecord>();
            IReadOnlyDictionary<int, (int Ups, int Downs)> before = new Dictionary<int, (int, int)>();
            for (int step = 0; step <= current; step++)
            {
                IReadOnlyDictionary<int, (int Ups, int Downs)> votes;
                IReadOnlyList<int> members;
                if (step < current)
                {
                    // A session from before the snapshots were kept has no screen here; its preferences start later.
                    if (!snapshots.TryGetValue(step + 1, out var snapshot))
                    {
                        before = new Dictionary<int, (int, int)>();
                        continue;
                    }
                    members = snapshot.Members;
                    votes = snapshot.Votes;
                }
                else
                {
                    members = population.Members.Select(m => m.Id).ToList();
                    votes = population.Members.ToDictionary(m => m.Id, m => (m.Ups, m.Downs));
                }
                var tiles = members.Select(id =>
                {
                    var (ups, downs) = votes[id];
                    var (upsBefore, downsBefore) = before.TryGetValue(id, out var carried) ? carried : (0, 0);
                    return new ScreenTile(id, ups, downs, upsBefore, downsBefore);
                }).ToList();
                var picks = new List<(int, PreferenceReason)>();
                if (steps.TryGetValue(step + 1, out var next) && next.ChosenByUser)
                    picks.AddRange(next.Parents.Select(id => (id, next.Liked ? PreferenceReason.MoreLikeThis : PreferenceReason.Parent)));
                picks.AddRange(saves.Where(s => s.Step == step).Select(s => (s.Id, PreferenceReason.Save)));
                screens.Add(new ScreenRecord(step, tiles, picks));
                before = votes;
            }
            return screens;
        }
    }
}
