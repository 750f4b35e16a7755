#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Refine
{
    /// <summary>One round of a refine: the strip of points shown (in the unit box of the tile's constants) and the variant the user picked.</summary>
    public sealed class RefineRound
    {
        /// <summary>A round showing <paramref name="points"/>, picked as <paramref name="pick"/> (a variant number from 1) or not yet (null).</summary>
        /// <exception cref="ArgumentException">Fewer than two points, points of different lengths or outside the box, or a pick that is not a variant.</exception>
        public RefineRound(IReadOnlyList<double[]> points, int? pick = null)
        {
            if (points == null || points.Count < 2) throw new ArgumentException("a refine strip has at least two variants", nameof(points));
            int dimensions = points[0].Length;
            foreach (var point in points)
            {
                if (point.Length != dimensions) throw new ArgumentException($"the strip's points have {dimensions} and {point.Length} coordinates", nameof(points));
                if (point.Any(x => !(x >= 0 && x <= 1))) throw new ArgumentException("a strip's points lie in the unit box", nameof(points));
            }
            if (pick is int n && (n < 1 || n > points.Count)) throw new ArgumentException($"variant {n} is not one of the strip's 1 to {points.Count}", nameof(pick));
            Points = points;
            Pick = pick;
        }

        /// <summary>The strip's points, variant 1 first: variant 1 is the refine's best so far, the others step along the round's line.</summary>
        public IReadOnlyList<double[]> Points { get; }

        /// <summary>The variant the user picked (from 1), or null while the round is shown.</summary>
        public int? Pick { get; }

        /// <summary>The picked point, or null.</summary>
        public double[]? Picked => Pick is int n ? Points[n - 1] : null;

        /// <summary>This round with variant <paramref name="pick"/> picked (or the pick taken back, for null).</summary>
        public RefineRound WithPick(int? pick) => new RefineRound(Points, pick);
    }
}
