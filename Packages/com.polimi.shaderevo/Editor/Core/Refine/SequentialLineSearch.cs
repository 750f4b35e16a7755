#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Refine
{
    /// <summary>
    /// Koyama et al.'s Sequential Line Search (SIGGRAPH 2017), shown as a strip of variants as in their Sequential Gallery
    /// (2020): the user's pick in each strip says it beats the strip's other variants; a <see cref="GaussianPreferenceModel"/> of all
    /// picks gives the best point so far x⁺ (the observed point of highest mean utility) and the point of highest expected
    /// improvement x_EI, and the next strip runs from x⁺ (variant 1, so "none is better" is a pick) to x_EI. As the model
    /// grows sure of the region around the picks, x_EI comes closer and the strips narrow in.
    /// </summary>
    public static class SequentialLineSearch
    {
        /// <summary>Variants per strip unless told: five, as in the Sequential Gallery's strips.</summary>
        public const int DefaultStripSize = 5;

        /// <summary>Coordinates are kept to this many decimals: short in the session file, and read back exactly.</summary>
        private const int Decimals = 6;

        /// <summary>
        /// The first strip: from <paramref name="start"/> (the tile's own point) to a point drawn uniformly in the box, as
        /// the method's first slider is random; nothing is known of the user's taste yet.
        /// </summary>
        public static RefineRound First(double[] start, int stripSize, Random random)
        {
            RequireStrip(stripSize);
            var end = new double[start.Length];
            for (int i = 0; i < end.Length; i++) end[i] = random.NextDouble();
            return Strip(start, end, stripSize);
        }

        /// <summary>The distinct points of <paramref name="rounds"/> and the preferences their picks imply (the pick over each other variant of its strip).</summary>
        public static (List<double[]> Points, List<(int Winner, int Loser)> Preferences) Data(IEnumerable<RefineRound> rounds)
        {
            var points = new List<double[]>();
            var preferences = new List<(int, int)>();
            int IndexOf(double[] point)
            {
                for (int i = 0; i < points.Count; i++)
                    if (points[i].SequenceEqual(point)) return i;
                points.Add(point);
                return points.Count - 1;
            }
            foreach (var round in rounds)
            {
                var indices = round.Points.Select(IndexOf).ToList();
                if (!(round.Pick is int pick)) continue;
                int winner = indices[pick - 1];
                foreach (var loser in indices.Distinct())
                    if (loser != winner) preferences.Add((winner, loser));
            }
            return (points, preferences);
        }

        /// <summary>The model of the picks in <paramref name="rounds"/>.</summary>
        public static GaussianPreferenceModel Model(IEnumerable<RefineRound> rounds)
        {
            var (points, preferences) = Data(rounds);
            return GaussianPreferenceModel.Fit(points, preferences, GaussianPreferenceModel.DefaultLengthScale(points.Count == 0 ? 1 : points[0].Length));
        }

        /// <summary>The observed point of highest mean utility under <paramref name="model"/> (the first of equals).</summary>
        public static double[] Best(GaussianPreferenceModel model)
        {
            int best = 0;
            for (int i = 1; i < model.Points.Count; i++)
                if (model.Utility(i) > model.Utility(best)) best = i;
            return model.Points[best];
        }

        /// <summary>
        /// The strip after <paramref name="rounds"/> (every one picked): from the best point so far to the point of highest
        /// expected improvement, searched with <paramref name="random"/>.
        /// </summary>
        public static RefineRound Next(IReadOnlyList<RefineRound> rounds, Random random)
        {
            if (rounds.Count == 0 || rounds.Any(r => r.Pick == null)) throw new ArgumentException("every round before the next must be picked", nameof(rounds));
            var model = Model(rounds);
            var best = Best(model);
            double bestUtility = model.Mean(best);
            var end = MaximiseImprovement(model, best, bestUtility, random);
            return Strip(best, end, rounds[0].Points.Count);
        }

        /// <summary>
        /// The point of highest expected improvement: the best of uniform draws and of draws around x⁺, then a few rounds of
        /// local search from the three best. Points within 0.01 of x⁺ are passed over, so the strip has a length.
        /// </summary>
        private static double[] MaximiseImprovement(GaussianPreferenceModel model, double[] best, double bestUtility, Random random)
        {
            int d = best.Length;
            var candidates = new List<(double[] Point, double Score)>();
            void Consider(double[] point)
            {
                if (Distance(point, best) < 0.01) return;
                candidates.Add((point, model.ExpectedImprovement(point, bestUtility)));
            }
            for (int i = 0; i < 128 + 16 * d; i++)
            {
                var point = new double[d];
                for (int j = 0; j < d; j++) point[j] = random.NextDouble();
                Consider(point);
            }
            foreach (double spread in new[] { 0.05, 0.15, 0.3 })
                for (int i = 0; i < 32; i++)
                    Consider(Around(best, spread, random));
            if (candidates.Count == 0) return First(best, 2, random).Points[1];
            var starts = candidates.OrderByDescending(c => c.Score).Take(3).ToList();
            var winner = starts[0];
            foreach (var start in starts)
            {
                var current = start;
                double spread = 0.1;
                for (int i = 0; i < 24; i++)
                {
                    var trial = Around(current.Point, spread, random);
                    if (Distance(trial, best) < 0.01) continue;
                    double score = model.ExpectedImprovement(trial, bestUtility);
                    if (score > current.Score) current = (trial, score);
                    else spread = Math.Max(0.005, spread * 0.7);
                }
                if (current.Score > winner.Score) winner = current;
            }
            return winner.Point;
        }

        /// <summary>A normal draw around <paramref name="centre"/> of deviation <paramref name="spread"/> per coordinate, kept in the box.</summary>
        private static double[] Around(double[] centre, double spread, Random random)
        {
            var point = new double[centre.Length];
            for (int j = 0; j < point.Length; j++)
            {
                double u1 = 1.0 - random.NextDouble(), u2 = random.NextDouble();
                double gaussian = Math.Sqrt(-2.0 * Math.Log(u1)) * Math.Cos(2 * Math.PI * u2);
                point[j] = Math.Min(1, Math.Max(0, centre[j] + gaussian * spread));
            }
            return point;
        }

        /// <summary><paramref name="count"/> points evenly from <paramref name="from"/> (exactly, variant 1) to <paramref name="to"/>, rounded.</summary>
        private static RefineRound Strip(double[] from, double[] to, int count)
        {
            var points = new List<double[]> { from };
            for (int k = 1; k < count; k++)
            {
                double t = (double)k / (count - 1);
                points.Add(from.Select((x, i) => Math.Min(1, Math.Max(0, Math.Round(x + t * (to[i] - x), Decimals)))).ToArray());
            }
            return new RefineRound(points);
        }

        /// <summary>The unit box's coordinates of a value, rounded as strips keep them.</summary>
        public static double Coordinate(double x) => Math.Min(1, Math.Max(0, Math.Round(x, Decimals)));

        private static double Distance(double[] a, double[] b)
        {
            double sum = 0;
            for (int i = 0; i < a.Length; i++) sum += (a[i] - b[i]) * (a[i] - b[i]);
            return Math.Sqrt(sum);
        }

        private static void RequireStrip(int stripSize)
        {
            if (stripSize < 2 || stripSize > 9) throw new ArgumentOutOfRangeException(nameof(stripSize), stripSize, "a refine strip shows 2 to 9 variants");
        }
    }
}
