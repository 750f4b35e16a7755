#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// The step size of <see cref="JitterConstantsMutation"/> (its <see cref="JitterConstantsMutation.Scale"/>), adapted to the
    /// user's response by Rechenberg's 1/5 success rule: each thumbs up on an offspring the jitter made multiplies it by
    /// <see cref="Grow"/>, each thumbs down by <see cref="Shrink"/> = Grow^(-1/4), so it holds still when one vote in five is an
    /// up, grows when more are, shrinks when fewer are. It is computed from the session's records (every individual's
    /// operations and votes, removed ones included), so the session file, an undo (which forgets the undone offspring and
    /// restores the votes) and a reopen all give it back, and a cleared vote takes its effect back. The exponents add
    /// up before the result is kept within [<see cref="Smallest"/>, <see cref="Largest"/>], so the order of the votes does not matter.
    /// </summary>
    public static class JitterStep
    {
        /// <summary>The scale before any vote: half the strength's step per constant, as every constant moves at once.</summary>
        public const double Initial = 0.5;

        /// <summary>The factor per thumbs up on a jittered offspring.</summary>
        public const double Grow = 1.5;

        /// <summary>The factor per thumbs down on a jittered offspring: Grow^(-1/4) (about 0.904), the 1/5 rule's balance.</summary>
        public static readonly double Shrink = Math.Pow(Grow, -0.25);

        /// <summary>The smallest scale: a step that still shows.</summary>
        public const double Smallest = 0.05;

        /// <summary>The largest scale: four times the strength's step, as far as a jitter should reach.</summary>
        public const double Largest = 4.0;

        /// <summary>The scale after the votes on the jittered offspring among <paramref name="records"/>.</summary>
        public static double Of(IEnumerable<Individual> records)
        {
            int ups = 0, downs = 0;
            foreach (var record in records.Where(Jittered))
            {
                ups += record.Ups;
                downs += record.Downs;
            }
            double scale = Initial * Math.Pow(Grow, ups - downs / 4.0);
            return Math.Min(Largest, Math.Max(Smallest, scale));
        }

        /// <summary>Whether <paramref name="individual"/> was made with a jitter of its constants (its record says so).</summary>
        public static bool Jittered(Individual individual) =>
            individual.Operations.Any(line => line.StartsWith(JitterConstantsMutation.RecordName + ":", StringComparison.Ordinal));
    }
}
