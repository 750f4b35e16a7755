#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Numerics
{
    /// <summary>
    /// Gaussian elimination with partial pivoting for the preference models' small dense systems (a few hundred
    /// unknowns at most: the pre-screen's Newton steps, the refine's Laplace approximation): no library (the core
    /// may use only what Unity has), and the same operations in the same order on every runtime.
    /// </summary>
    internal sealed class DenseSolver
    {
        private readonly double[,] lu;
        private readonly int[] pivot;

        /// <summary>Factors the square matrix <paramref name="matrix"/> (which is not changed).</summary>
        /// <exception cref="InvalidOperationException">The matrix is singular.</exception>
        public DenseSolver(double[,] matrix)
        {
            int n = matrix.GetLength(0);
            lu = (double[,])matrix.Clone();
            pivot = new int[n];
            for (int i = 0; i < n; i++) pivot[i] = i;
            for (int k = 0; k < n; k++)
            {
                int best = k;
                for (int i = k + 1; i < n; i++)
                    if (Math.Abs(lu[i, k]) > Math.Abs(lu[best, k])) best = i;
                if (Math.Abs(lu[best, k]) < 1e-300) throw new InvalidOperationException("the system is singular");
                if (best != k)
                {
                    for (int j = 0; j < n; j++) (lu[k, j], lu[best, j]) = (lu[best, j], lu[k, j]);
                    (pivot[k], pivot[best]) = (pivot[best], pivot[k]);
                }
                for (int i = k + 1; i < n; i++)
                {
                    double factor = lu[i, k] /= lu[k, k];
                    if (factor == 0) continue;
                    for (int j = k + 1; j < n; j++) lu[i, j] -= factor * lu[k, j];
                }
            }
        }

        /// <summary>The x with matrix · x = <paramref name="b"/>.</summary>
        public double[] Solve(double[] b)
        {
            int n = pivot.Length;
            var x = new double[n];
            for (int i = 0; i < n; i++)
            {
                double sum = b[pivot[i]];
                for (int j = 0; j < i; j++) sum -= lu[i, j] * x[j];
                x[i] = sum;
            }
            for (int i = n - 1; i >= 0; i--)
            {
                double sum = x[i];
                for (int j = i + 1; j < n; j++) sum -= lu[i, j] * x[j];
                x[i] = sum / lu[i, i];
            }
            return x;
        }
    }
}
