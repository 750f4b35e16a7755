#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Numerics;

namespace Polimi.ShaderEvo.Core.Refine
{
    /// <summary>
    /// A Gaussian-process preference model (Chu and Ghahramani 2005): a latent utility f over the unit box with a
    /// squared-exponential prior, and a Bradley-Terry (logistic) likelihood for each pairwise preference, p(a ≻ b) =
    /// σ((f(a) − f(b)) / <see cref="Sharpness"/>). The posterior is the Laplace approximation at the MAP utilities,
    /// found by damped Newton steps from zero: fixed hyperparameters and a fixed order of operations, so the same
    /// points and preferences always give the same model (a reopened or undone refine refits it exactly).
    /// </summary>
    public sealed class GaussianPreferenceModel
    {
        /// <summary>The prior variance of the utility.</summary>
        public const double SignalVariance = 1.0;

        /// <summary>
        /// The likelihood's scale: a utility gap of this much makes a preference 73% likely. Small against the prior's spread,
        /// so a few consistent picks already rank points firmly, while a contradicting pick is still absorbed.
        /// </summary>
        public const double Sharpness = 0.02;

        /// <summary>The kernel's length scale per √dimension of the box: 0.25√d, a quarter of the box's diagonal scale.</summary>
        public const double LengthPerRootDimension = 0.25;

        private const int MaxNewtonSteps = 100;
        private readonly IReadOnlyList<double[]> points;
        private readonly double[] alpha;
        private readonly double[] utilities;
        private readonly double[,] covarianceCorrection;
        private readonly double inverseTwoLengthSquared;

        private GaussianPreferenceModel(IReadOnlyList<double[]> points, double lengthScale, double[] alpha, double[] utilities, double[,] correction)
        {
            this.points = points;
            this.alpha = alpha;
            this.utilities = utilities;
            covarianceCorrection = correction;
            LengthScale = lengthScale;
            inverseTwoLengthSquared = 1 / (2 * lengthScale * lengthScale);
        }

        /// <summary>The kernel's length scale.</summary>
        public double LengthScale { get; }

        /// <summary>The points the model was fitted on.</summary>
        public IReadOnlyList<double[]> Points => points;

        /// <summary>The MAP utility of fitted point <paramref name="index"/>.</summary>
        public double Utility(int index) => utilities[index];

        /// <summary>The default length scale in a box of <paramref name="dimensions"/> dimensions (<see cref="LengthPerRootDimension"/>).</summary>
        public static double DefaultLengthScale(int dimensions) => LengthPerRootDimension * Math.Sqrt(Math.Max(1, dimensions));

        /// <summary>
        /// The model of <paramref name="preferences"/> (winner and loser, indices into <paramref name="points"/>, distinct points of
        /// one box) with the kernel's <paramref name="lengthScale"/>.
        /// </summary>
        /// <exception cref="ArgumentException">A preference names a point that is not there, or a point against itself.</exception>
        public static GaussianPreferenceModel Fit(IReadOnlyList<double[]> points, IReadOnlyList<(int Winner, int Loser)> preferences, double lengthScale)
        {
            if (!(lengthScale > 0)) throw new ArgumentOutOfRangeException(nameof(lengthScale), lengthScale, "the length scale must be positive");
            int n = points.Count;
            foreach (var (winner, loser) in preferences)
                if (winner < 0 || winner >= n || loser < 0 || loser >= n || winner == loser)
                    throw new ArgumentException($"a preference {winner} over {loser} does not name two of the {n} points", nameof(preferences));
            double inverse = 1 / (2 * lengthScale * lengthScale);
            var k = new double[n, n];
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) k[i, j] = Kernel(points[i], points[j], inverse);

            // Newton on a, with f = K a: each step solves (I + W K) a' = W f + g, halved while it lowers the log posterior.
            var a = new double[n];
            var f = new double[n];
            double objective = LogPosterior(f, a, preferences);
            for (int step = 0; step < MaxNewtonSteps; step++)
            {
                var (gradient, w) = Derivatives(f, preferences);
                var system = new double[n, n];
                var rhs = new double[n];
                for (int i = 0; i < n; i++)
                {
                    for (int j = 0; j < n; j++)
                    {
                        double sum = i == j ? 1 : 0;
                        for (int m = 0; m < n; m++) sum += w[i, m] * k[m, j];
                        system[i, j] = sum;
                    }
                    double wf = 0;
                    for (int m = 0; m < n; m++) wf += w[i, m] * f[m];
                    rhs[i] = wf + gradient[i];
                }
                var proposed = new DenseSolver(system).Solve(rhs);
                double[] nextF = Multiply(k, proposed);
                double next = LogPosterior(nextF, proposed, preferences);
                for (int halving = 0; halving < 20 && next < objective; halving++)
                {
                    for (int i = 0; i < n; i++) proposed[i] = (proposed[i] + a[i]) / 2;
                    nextF = Multiply(k, proposed);
                    next = LogPosterior(nextF, proposed, preferences);
                }
                double change = 0;
                for (int i = 0; i < n; i++) change = Math.Max(change, Math.Abs(nextF[i] - f[i]));
                a = proposed;
                f = nextF;
                objective = next;
                if (change < 1e-10) break;
            }

            // The predictive variance is k(x,x) − kᵀ (I + W K)⁻¹ W k, with W the likelihood's curvature at the MAP.
            var (_, curvature) = Derivatives(f, preferences);
            var correction = new double[n, n];
            if (n > 0)
            {
                var identityPlusWk = new double[n, n];
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < n; j++)
                    {
                        double sum = i == j ? 1 : 0;
                        for (int m = 0; m < n; m++) sum += curvature[i, m] * k[m, j];
                        identityPlusWk[i, j] = sum;
                    }
                var solver = new DenseSolver(identityPlusWk);
                var column = new double[n];
                for (int j = 0; j < n; j++)
                {
                    for (int i = 0; i < n; i++) column[i] = curvature[i, j];
                    var solved = solver.Solve(column);
                    for (int i = 0; i < n; i++) correction[i, j] = solved[i];
                }
            }
            return new GaussianPreferenceModel(points, lengthScale, a, f, correction);
        }

        /// <summary>The posterior mean utility at <paramref name="x"/>.</summary>
        public double Mean(double[] x)
        {
            double sum = 0;
            for (int i = 0; i < points.Count; i++) sum += alpha[i] * Kernel(x, points[i], inverseTwoLengthSquared);
            return sum;
        }

        /// <summary>The posterior variance of the utility at <paramref name="x"/>.</summary>
        public double Variance(double[] x)
        {
            int n = points.Count;
            var kx = new double[n];
            for (int i = 0; i < n; i++) kx[i] = Kernel(x, points[i], inverseTwoLengthSquared);
            double reduction = 0;
            for (int i = 0; i < n; i++)
            {
                double row = 0;
                for (int j = 0; j < n; j++) row += covarianceCorrection[i, j] * kx[j];
                reduction += kx[i] * row;
            }
            return Math.Max(1e-12, SignalVariance - reduction);
        }

        /// <summary>The expected improvement of the utility at <paramref name="x"/> over <paramref name="best"/> (Močkus; Brochu et al. 2007).</summary>
        public double ExpectedImprovement(double[] x, double best)
        {
            double mean = Mean(x), sigma = Math.Sqrt(Variance(x));
            double gap = mean - best, z = gap / sigma;
            return gap * NormalCdf(z) + sigma * Math.Exp(-z * z / 2) / Math.Sqrt(2 * Math.PI);
        }

        private static double Kernel(double[] x, double[] y, double inverseTwoLengthSquared)
        {
            double distance = 0;
            for (int i = 0; i < x.Length; i++)
            {
                double d = x[i] - y[i];
                distance += d * d;
            }
            return SignalVariance * Math.Exp(-distance * inverseTwoLengthSquared);
        }

        private static double[] Multiply(double[,] matrix, double[] vector)
        {
            int n = vector.Length;
            var result = new double[n];
            for (int i = 0; i < n; i++)
            {
                double sum = 0;
                for (int j = 0; j < n; j++) sum += matrix[i, j] * vector[j];
                result[i] = sum;
            }
            return result;
        }

        /// <summary>The log likelihood's gradient and its negative Hessian W in the utilities.</summary>
        private static (double[] Gradient, double[,] W) Derivatives(double[] f, IReadOnlyList<(int Winner, int Loser)> preferences)
        {
            int n = f.Length;
            var gradient = new double[n];
            var w = new double[n, n];
            foreach (var (winner, loser) in preferences)
            {
                double p = Logistic((f[winner] - f[loser]) / Sharpness);
                double slope = (1 - p) / Sharpness, curvature = p * (1 - p) / (Sharpness * Sharpness);
                gradient[winner] += slope;
                gradient[loser] -= slope;
                w[winner, winner] += curvature;
                w[loser, loser] += curvature;
                w[winner, loser] -= curvature;
                w[loser, winner] -= curvature;
            }
            return (gradient, w);
        }

        /// <summary>log p(preferences | f) − ½ aᵀ K a, with f = K a.</summary>
        private static double LogPosterior(double[] f, double[] a, IReadOnlyList<(int Winner, int Loser)> preferences)
        {
            double sum = 0;
            foreach (var (winner, loser) in preferences) sum += LogLogistic((f[winner] - f[loser]) / Sharpness);
            for (int i = 0; i < f.Length; i++) sum -= a[i] * f[i] / 2;
            return sum;
        }

        private static double Logistic(double z) => z >= 0 ? 1 / (1 + Math.Exp(-z)) : Math.Exp(z) / (1 + Math.Exp(z));

        private static double LogLogistic(double z) => z >= 0 ? -Math.Log(1 + Math.Exp(-z)) : z - Math.Log(1 + Math.Exp(z));

        /// <summary>Φ(z), by Numerical Recipes' erfc (relative error under 1.2e-7): enough to rank candidates.</summary>
        private static double NormalCdf(double z)
        {
            double x = -z / Math.Sqrt(2), t = 1 / (1 + 0.5 * Math.Abs(x));
            double erfc = t * Math.Exp(-x * x - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 + t * (-0.18628806 + t * (0.27886807
                + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))));
            return 0.5 * (x >= 0 ? erfc : 2 - erfc);
        }
    }
}
