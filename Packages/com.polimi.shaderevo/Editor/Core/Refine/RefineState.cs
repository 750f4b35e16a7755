#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Refine
{
    /// <summary>
    /// A refine in progress, as the session keeps it: the member refined, the seed drawn from the session's generator
    /// when it started, and its rounds (every one picked but the last, which is shown). Round r's random draws come from a
    /// generator seeded from the seed and r alone, so the strips are a function of the tile, the seed and the picks: a
    /// reopened session shows the same strip, and a pick undone and made again gives the same next strip.
    /// </summary>
    public sealed class RefineState
    {
        /// <summary>A refine of member <paramref name="member"/> with <paramref name="seed"/> and <paramref name="rounds"/>.</summary>
        /// <exception cref="ArgumentException">No round, strips of different sizes or boxes, or a round before the last not picked or the last picked.</exception>
        public RefineState(int member, int seed, IReadOnlyList<RefineRound> rounds)
        {
            if (rounds == null || rounds.Count == 0) throw new ArgumentException("a refine shows at least one strip", nameof(rounds));
            if (rounds.Any(r => r.Points.Count != rounds[0].Points.Count || r.Points[0].Length != rounds[0].Points[0].Length))
                throw new ArgumentException("every strip of a refine has the same number of variants, in the same box", nameof(rounds));
            if (rounds.Take(rounds.Count - 1).Any(r => r.Pick == null)) throw new ArgumentException("every round but the last is picked", nameof(rounds));
            if (rounds[rounds.Count - 1].Pick != null) throw new ArgumentException("the last round is the one shown, not yet picked", nameof(rounds));
            Member = member;
            Seed = seed;
            Rounds = rounds;
        }

        /// <summary>The id of the member refined (the tile).</summary>
        public int Member { get; }

        /// <summary>The seed of the refine's draws, taken from the session's generator at the start.</summary>
        public int Seed { get; }

        /// <summary>The rounds, oldest first; the last is the strip shown.</summary>
        public IReadOnlyList<RefineRound> Rounds { get; }

        /// <summary>The strip shown.</summary>
        public RefineRound Current => Rounds[Rounds.Count - 1];

        /// <summary>The variants per strip.</summary>
        public int StripSize => Current.Points.Count;

        /// <summary>How many picks have been made.</summary>
        public int Picks => Rounds.Count - 1;

        /// <summary>The point of the last pick (what finishing keeps), or null before the first.</summary>
        public double[]? LastPicked => Picks == 0 ? null : Rounds[Rounds.Count - 2].Picked;

        /// <summary>A new refine of <paramref name="member"/> from its point <paramref name="start"/>, its first strip of <paramref name="stripSize"/> variants.</summary>
        public static RefineState Start(int member, double[] start, int stripSize, int seed) =>
            new RefineState(member, seed, new[] { SequentialLineSearch.First(start, stripSize, RoundRandom(seed, 0)) });

        /// <summary>This refine after variant <paramref name="variant"/> (from 1) of the shown strip is picked: the next strip is added.</summary>
        /// <exception cref="ArgumentException">No such variant.</exception>
        public RefineState Pick(int variant)
        {
            if (variant < 1 || variant > StripSize) throw new ArgumentException($"variant {variant} is not one of the strip's 1 to {StripSize}", nameof(variant));
            var picked = Rounds.Take(Rounds.Count - 1).Append(Current.WithPick(variant)).ToList();
            picked.Add(SequentialLineSearch.Next(picked, RoundRandom(Seed, picked.Count)));
            return new RefineState(Member, Seed, picked);
        }

        /// <summary>This refine before its last pick, or null when none was made.</summary>
        public RefineState? Unpick() => Picks == 0 ? null
            : new RefineState(Member, Seed, Rounds.Take(Rounds.Count - 2).Append(Rounds[Rounds.Count - 2].WithPick(null)).ToList());

        private static Random RoundRandom(int seed, int round) => new SessionRandom(unchecked(seed * 7919 + round));
    }
}
