#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Numerics;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// A Bradley–Terry ideal-point model of the user's taste: a tile with features φ (standardised over the
    /// tiles it was fitted on) has utility <c>w·φ − β‖φ‖²/d</c> with β ≥ 0 (the user likes tiles near an ideal
    /// point, <c>w·d/(2β)</c>, rather than more and more of something), and prefers a to b with probability
    /// σ(u(a) − u(b)). Fitted by L2-regularised logistic regression on preference pairs with a fixed number of
    /// Newton steps from zero, β projected back to 0 after each: deterministic, no tolerance to tune.
    /// </summary>
    public sealed class PreferenceModel
    {
        /// <summary>Newton steps per fit.</summary>
        public const int NewtonSteps = 8;

        /// <summary>The L2 penalty λ/2·‖(w, β)‖² on standardised features.</summary>
        public const double Regularisation = 1.0;

        private readonly double[] mean;
        private readonly double[] scale;
        private readonly double[] weights;

        private PreferenceModel(double[] mean, double[] scale, double[] weights, double beta)
        {
            this.mean = mean;
            this.scale = scale;
            this.weights = weights;
            Beta = beta;
        }

        /// <summary>How strongly the user's taste has an ideal point (0: utility linear in the features).</summary>
        public double Beta { get; }

        /// <summary>
        /// The model fitted to <paramref name="preferences"/>, each individual described by <paramref name="features"/>: the
        /// same preference said again (a tile that stays on screen through several votes) is one pair, weighted by how often.
        /// </summary>
        public static PreferenceModel Fit(IEnumerable<PairwisePreference> preferences, Func<int, double[]> features)
        {
            var counts = new Dictionary<(int, int), int>();
            var order = new List<(int Winner, int Loser)>();
            foreach (var preference in preferences)
            {
                var key = (preference.Winner, preference.Loser);
                if (counts.TryGetValue(key, out int count)) counts[key] = count + 1;
                else
                {
                    counts[key] = 1;
                    order.Add(key);
                }
            }
            return Fit(order.Select(k => (features(k.Winner), features(k.Loser), (double)counts[k])).ToList());
        }

        /// <summary>
        /// The model fitted to <paramref name="pairs"/> (the winner's features, the loser's, and how many times
        /// the user said so), all of one length.
        /// </summary>
        public static PreferenceModel Fit(IReadOnlyList<(double[] Winner, double[] Loser, double Weight)> pairs)
        {
            if (pairs.Count == 0) throw new ArgumentException("a model is fitted to at least one preference", nameof(pairs));
            int d = pairs[0].Winner.Length;
            var (mean, scale) = Standardisation(pairs, d);
            int n = d + 1;
            // Each pair's difference: the winner's standardised features minus the loser's, then minus the difference of their squared norms.
            var rows = pairs.Select(p =>
            {
                var row = new double[n];
                var a = Standardised(p.Winner, mean, scale);
                var b = Standardised(p.Loser, mean, scale);
                for (int i = 0; i < d; i++) row[i] = a[i] - b[i];
                row[d] = -(Norm(a) - Norm(b));
                return row;
            }).ToList();
            var theta = new double[n];
            for (int step = 0; step < NewtonSteps; step++)
            {
                var gradient = new double[n];
                var hessian = new double[n, n];
                for (int i = 0; i < n; i++)
                {
                    gradient[i] = Regularisation * theta[i];
                    hessian[i, i] = Regularisation;
                }
                for (int r = 0; r < rows.Count; r++)
                {
                    var x = rows[r];
                    double margin = 0;
                    for (int i = 0; i < n; i++) margin += theta[i] * x[i];
                    double p = Sigmoid(margin), weight = pairs[r].Weight;
                    double g = -(1 - p) * weight, h = p * (1 - p) * weight;
                    for (int i = 0; i < n; i++)
                    {
                        if (x[i] == 0) continue;
                        gradient[i] += g * x[i];
                        double hx = h * x[i];
                        for (int j = i; j < n; j++) hessian[i, j] += hx * x[j];
                    }
                }
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < i; j++) hessian[i, j] = hessian[j, i];
                var delta = new DenseSolver(hessian).Solve(gradient);
                for (int i = 0; i < n; i++) theta[i] -= delta[i];
                theta[d] = Math.Max(0, theta[d]);
            }
            return new PreferenceModel(mean, scale, theta.Take(d).ToArray(), theta[d]);
        }

        /// <summary>The utility of a tile with <paramref name="features"/>: higher is liked better.</summary>
        public double Utility(double[] features)
        {
            var z = Standardised(features, mean, scale);
            double u = 0;
            for (int i = 0; i < z.Length; i++) u += weights[i] * z[i];
            return u - Beta * Norm(z);
        }

        /// <summary>The share of <paramref name="pairs"/> whose winner the model gives the higher utility (a tie counts half); 0 for none.</summary>
        public double Accuracy(IReadOnlyList<(double[] Winner, double[] Loser)> pairs)
        {
            if (pairs.Count == 0) return 0;
            double right = 0;
            foreach (var (winner, loser) in pairs)
            {
                double a = Utility(winner), b = Utility(loser);
                right += a > b ? 1 : a == b ? 0.5 : 0;
            }
            return right / pairs.Count;
        }

        private static (double[] Mean, double[] Scale) Standardisation(IReadOnlyList<(double[] Winner, double[] Loser, double Weight)> pairs, int d)
        {
            var mean = new double[d];
            var scale = new double[d];
            double total = 0;
            foreach (var (winner, loser, weight) in pairs)
            {
                if (winner.Length != d || loser.Length != d) throw new ArgumentException($"every tile has {d} features", nameof(pairs));
                total += 2 * weight;
                for (int i = 0; i < d; i++) mean[i] += weight * (winner[i] + loser[i]);
            }
            for (int i = 0; i < d; i++) mean[i] /= total;
            foreach (var (winner, loser, weight) in pairs)
                for (int i = 0; i < d; i++)
                    scale[i] += weight * ((winner[i] - mean[i]) * (winner[i] - mean[i]) + (loser[i] - mean[i]) * (loser[i] - mean[i]));
            // A feature that never varies says nothing: it stays 0 after centring, whatever its scale.
            for (int i = 0; i < d; i++) scale[i] = scale[i] > 1e-12 * total ? Math.Sqrt(scale[i] / total) : 1;
            return (mean, scale);
        }

        private static double[] Standardised(double[] features, double[] mean, double[] scale)
        {
            var z = new double[features.Length];
            for (int i = 0; i < z.Length; i++) z[i] = (features[i] - mean[i]) / scale[i];
            return z;
        }

        /// <summary>‖z‖²/d: the ideal-point term, on the scale of one feature.</summary>
        private static double Norm(double[] z)
        {
            double sum = 0;
            foreach (double v in z) sum += v * v;
            return sum / z.Length;
        }

        private static double Sigmoid(double x) => x >= 0 ? 1 / (1 + Math.Exp(-x)) : Math.Exp(x) / (1 + Math.Exp(x));
    }
}
