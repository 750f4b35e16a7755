#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// A user who has a target in mind. On every screen it ranks the tiles by the distance of what it
    /// sees of them to the target (<see cref="UserEyes"/>: the object only, three frames when either moves)
    /// as its <see cref="ChoiceNoise"/> perceives it (exactly at noise 0; ties by id), then, in this order:
    /// <list type="number">
    /// <item>if the tile it ranks first is within <see cref="UserRule.Threshold"/>, saves it and stops: reached;</item>
    /// <item>if that tile is within <see cref="UserRule.SaveDistance"/> and closer than anything saved, saves it;</item>
    /// <item>with <see cref="UserRule.LikeMargin"/> set and a scheme that has the step (<see cref="IMoreLikeThis"/>), when the tile it ranks first beats the second by that margin (perceived
    /// distances), says "more like this" of it (one action) and breeds that step from it alone;</item>
    /// <item>otherwise, every <see cref="UserRule.PickEvery"/>-th screen, picks the two it ranks first as parents (two actions);</item>
    /// <item>otherwise gives a thumbs up to the <see cref="UserRule.Votes"/> it ranks first and, when a thumbs down means
    /// something to the session's scheme (<see cref="IBreedingScheme.TakesDownVotes"/>), a thumbs down to as many
    /// it ranks last, never voting twice on the same tile;</item>
    /// </list>
    /// and goes on to the next step. With <see cref="UserRule.RefineWithin"/> above 0, a first-ranked tile that close (and not
    /// within the threshold) is refined instead, once per tile: one action to open the refine, one per pick of the variant it
    /// ranks first in each strip (each strip a screen whose variants but the first are new tiles), until a pick is within the
    /// threshold, <see cref="UserRule.RefineRounds"/> picks, or <see cref="UserRule.RefineStale"/> picks in a row bring nothing
    /// closer; then one action keeps the last pick (when it is not the tile) or cancels, and the next screen is the grid. The threshold and the save distance are judged on the first tile's
    /// true distance (they are the benchmark's criteria, not a perception); which tile is first, and every
    /// vote and pick, follow the noisy ranking. It stops unreached when an action would exceed the budget, at the
    /// step limit, or when the session cannot breed. Each screen's modelled seconds are <see cref="UserTime.Screen"/>'s.
    /// Each graph's distance is measured once (by fingerprint); the session's and the noise's generators are apart,
    /// so a seed, the noise seed and the actions reproduce a run.
    /// </summary>
    public sealed class SimulatedUser
    {
        private readonly UserEyes eyes;
        private readonly ChoiceNoise noise;
        private readonly UserRule rule;

        /// <summary>A user aiming at <paramref name="target"/>, seeing previews rendered by <paramref name="judge"/>.</summary>
        /// <exception cref="ArgumentException">The rule has problems.</exception>
        public SimulatedUser(GraphDocument target, PreviewJudge judge, UserRule rule)
        {
            var problems = rule.Problems();
            if (problems.Count > 0) throw new ArgumentException("bad simulated user: " + string.Join("; ", problems), nameof(rule));
            this.rule = rule;
            eyes = new UserEyes(target, judge);
            noise = new ChoiceNoise(rule.Noise, rule.NoiseSeed);
        }

        /// <summary>The true distance of <paramref name="individual"/> to the target, as the user's eyes see it (<see cref="UserEyes"/>).</summary>
        public double DistanceOf(Individual individual) => eyes.Distance(individual.Document!, individual.Fingerprint);

        /// <summary>
        /// Runs <paramref name="session"/> (in memory, <see cref="EvolutionSession.InMemory"/>, or in a folder) until
        /// the target is reached or the user gives up, acting through the session's own actions as a user does.
        /// Saved elites go to <paramref name="saveFolder"/> (nothing is written for a session in memory).
        /// </summary>
        public SimulationResult Run(EvolutionSession session, string saveFolder = "saved")
        {
            var screens = new List<SimulationStep>();
            var voted = new HashSet<(int, Vote)>();
            var seen = new HashSet<int>();
            var refined = new HashSet<int>();
            // Refine variants are new tiles the user looked at, though never members.
            int stripTiles = 0;
            int actions = 0;
            double seconds = 0;
            double best = double.PositiveInfinity, saved = double.PositiveInfinity;
            int bestId = 0;
            GraphDocument? bestGraph = null;
            for (int screen = 0; ; screen++)
            {
                // Perceived in member order, so the noise's draws do not depend on the ranking.
                var ranked = session.Members.Select(m => (Member: m, Distance: DistanceOf(m))).Select(x => (x.Member, x.Distance, Perceived: noise.Perceive(x.Distance)))
                    .OrderBy(x => x.Perceived).ThenBy(x => x.Member.Id).ToList();
                var closest = ranked[0];
                var nearest = ranked.OrderBy(x => x.Distance).ThenBy(x => x.Member.Id).First();
                int newTiles = ranked.Count(x => !seen.Contains(x.Member.Id));
                seen.UnionWith(ranked.Select(x => x.Member.Id));
                if (nearest.Distance < best)
                {
                    best = nearest.Distance;
                    bestId = nearest.Member.Id;
                    bestGraph = nearest.Member.Document;
                }
                int before = actions;
                string? stop = null;
                bool reached = false;
                bool Spend(int count)
                {
                    if (actions + count > rule.Budget)
                    {
                        stop = $"budget of {rule.Budget} actions spent";
                        return false;
                    }
                    actions += count;
                    return true;
                }

                if (closest.Distance <= rule.Threshold)
                {
                    if (Spend(1))
                    {
                        session.SaveElite(closest.Member.Id, saveFolder);
                        reached = true;
                        stop = $"#{closest.Member.Id} at {Format(closest.Distance)}";
                    }
                }
                else if (closest.Distance <= rule.SaveDistance && closest.Distance < saved)
                {
                    if (Spend(1))
                    {
                        session.SaveElite(closest.Member.Id, saveFolder);
                        saved = closest.Distance;
                    }
                }
                if (stop == null && rule.RefineWithin > 0 && closest.Distance <= rule.RefineWithin && session.Scheme.Mode == SessionMode.Steady && refined.Add(closest.Member.Id))
                {
                    // The Refine click is this screen's; the strips are screens of their own.
                    bool opened = Spend(1);
                    double gridSeconds = rule.Time.Screen(actions - before, newTiles, ranked.Count - newTiles, false);
                    seconds += gridSeconds;
                    screens.Add(new SimulationStep(session.Step, actions - before, actions, best, nearest.Distance, newTiles, gridSeconds, seconds));
                    stop = !opened ? stop : Refine(session, closest.Member.Id, closest.Distance, Spend, screens, ref seconds, best, ref actions, ref stripTiles);
                    if (stop != null) return new SimulationResult(false, stop, actions, session.Step, best, bestId, bestGraph!, screens, seen.Count + stripTiles, seconds);
                    continue;
                }
                List<int>? parents = null;
                int? liked = null;
                if (stop == null && session.Scheme is IMoreLikeThis && ClearlyClosest(ranked.Select(x => x.Perceived).ToList()))
                {
                    if (Spend(1)) liked = closest.Member.Id;
                }
                else if (stop == null && screen % rule.PickEvery == rule.PickEvery - 1 && ranked.Count >= 2)
                {
                    if (Spend(2)) parents = new List<int> { ranked[0].Member.Id, ranked[1].Member.Id };
                }
                else if (stop == null)
                {
                    var ups = ranked.Take(rule.Votes).Select(x => x.Member.Id).ToList();
                    var downs = session.Scheme.TakesDownVotes ? ranked.AsEnumerable().Reverse().Take(rule.Votes).Select(x => x.Member.Id).Where(id => !ups.Contains(id)).ToList() : new List<int>();
                    foreach (var (ids, vote) in new[] { (ups, Vote.Up), (downs, Vote.Down) })
                        foreach (int id in ids)
                        {
                            if (stop != null || voted.Contains((id, vote))) continue;
                            if (!Spend(1)) break;
                            voted.Add((id, vote));
                            session.Rate(id, vote);
                        }
                }
                if (stop == null && session.Step >= rule.MaxSteps) stop = $"step limit of {rule.MaxSteps} reached";
                double screenSeconds = rule.Time.Screen(actions - before, newTiles, ranked.Count - newTiles, stop == null);
                seconds += screenSeconds;
                screens.Add(new SimulationStep(session.Step, actions - before, actions, best, nearest.Distance, newTiles, screenSeconds, seconds));
                if (stop != null) return new SimulationResult(reached, stop, actions, session.Step, best, bestId, bestGraph!, screens, seen.Count + stripTiles, seconds);
                try
                {
                    if (liked is int id) session.BreedLike(id);
                    else session.Breed(parents);
                }
                catch (EvolutionException e)
                {
                    return new SimulationResult(false, "the session could not breed: " + e.Message, actions, session.Step, best, bestId, bestGraph!, screens, seen.Count + stripTiles, seconds);
                }
            }
        }

        /// <summary>Whether the rule says "more like this": a like margin, and the first of <paramref name="perceived"/> (ranked) ahead of the second by it.</summary>
        private bool ClearlyClosest(IReadOnlyList<double> perceived) =>
            rule.LikeMargin is double margin && perceived.Count >= 2 && perceived[1] - perceived[0] >= margin;

        /// <summary>
        /// One refine of member <paramref name="tile"/> (at <paramref name="distance"/>), as the class says; each strip is a screen of
        /// <paramref name="screens"/>. Returns why the user stopped (the budget), or null to go on.
        /// </summary>
        private string? Refine(EvolutionSession session, int tile, double distance, Func<int, bool> spend, List<SimulationStep> screens, ref double seconds, double best, ref int actions, ref int stripTiles)
        {
            session.StartRefine(tile);
            double closest = distance;
            int stale = 0;
            for (int round = 1; ; round++)
            {
                int before = actions;
                var strip = session.RefineStrip();
                var distances = strip.Select(v => eyes.Distance(v)).ToList();
                // Perceived in strip order, then the first of the perceived closest.
                var perceived = distances.Select(noise.Perceive).ToList();
                int pick = Enumerable.Range(0, strip.Count).OrderBy(i => perceived[i]).ThenBy(i => i).First();
                string? stop = null;
                bool last = false;
                if (spend(1))
                {
                    session.PickVariant(pick + 1);
                    if (distances[pick] < closest)
                    {
                        closest = distances[pick];
                        stale = 0;
                    }
                    else stale++;
                    // The closing click (keep or cancel) is on the last strip's screen.
                    last = round >= rule.RefineRounds || closest <= rule.Threshold || stale >= rule.RefineStale;
                    if (last && spend(1)) Close(session);
                    else if (last) stop = $"budget of {rule.Budget} actions spent";
                }
                else stop = $"budget of {rule.Budget} actions spent";
                stripTiles += strip.Count - 1;
                double stripSeconds = rule.Time.Screen(actions - before, strip.Count - 1, 1, false);
                seconds += stripSeconds;
                screens.Add(new SimulationStep(session.Step, actions - before, actions, best, distances.Min(), strip.Count - 1, stripSeconds, seconds, strip: true));
                if (stop != null || last) return stop;
            }
        }

        /// <summary>Keeps the refine's last pick when it is not the tile itself (nor a copy of a member), else cancels.</summary>
        private static void Close(EvolutionSession session)
        {
            if (session.Refining!.LastPicked is double[] last && !last.SequenceEqual(session.RefineBox().Origin))
            {
                try
                {
                    session.FinishRefine();
                    return;
                }
                catch (EvolutionException)
                {
                    // The pick computes what a member does: nothing to keep.
                }
            }
            session.CancelRefine();
        }

        private static string Format(double distance) => distance.ToString("0.####", CultureInfo.InvariantCulture);
    }
}
