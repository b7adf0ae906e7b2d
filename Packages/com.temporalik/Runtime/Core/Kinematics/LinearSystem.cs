using System;

namespace TemporalIK.Core.Kinematics
{
    /// <summary>
    /// Small dense linear systems (normal equations of least-squares fits), solved in double precision.
    /// </summary>
    public static class LinearSystem
    {
        /// <summary>
        /// Solves a · x = b by Gaussian elimination with partial pivoting, in place (<paramref name="a"/> and
        /// <paramref name="b"/> are overwritten). False, with <paramref name="x"/> null, when a pivot is not larger
        /// than <paramref name="pivotTolerance"/> times the largest diagonal entry's magnitude (0: only an exact zero
        /// or NaN), i.e. the system is singular for the caller's purpose.
        /// </summary>
        public static bool TrySolve(double[,] a, double[] b, double pivotTolerance, out double[] x)
        {
            if (a == null) throw new ArgumentNullException(nameof(a));
            if (b == null) throw new ArgumentNullException(nameof(b));
            int n = b.Length;
            if (a.GetLength(0) != n || a.GetLength(1) != n)
                throw new ArgumentException($"expected a {n} x {n} matrix for {n} right-hand sides", nameof(a));
            double scale = 0;
            for (int i = 0; i < n; i++) scale = Math.Max(scale, Math.Abs(a[i, i]));
            x = null;
            for (int col = 0; col < n; col++)
            {
                int pivot = col;
                for (int r = col + 1; r < n; r++)
                    if (Math.Abs(a[r, col]) > Math.Abs(a[pivot, col])) pivot = r;
                if (!(Math.Abs(a[pivot, col]) > pivotTolerance * scale)) return false;
                if (pivot != col)
                {
                    for (int c = 0; c < n; c++) (a[col, c], a[pivot, c]) = (a[pivot, c], a[col, c]);
                    (b[col], b[pivot]) = (b[pivot], b[col]);
                }
                for (int r = col + 1; r < n; r++)
                {
                    double f = a[r, col] / a[col, col];
                    if (f == 0) continue;
                    for (int c = col; c < n; c++) a[r, c] -= f * a[col, c];
                    b[r] -= f * b[col];
                }
            }
            x = new double[n];
            for (int r = n - 1; r >= 0; r--)
            {
                double sum = b[r];
                for (int c = r + 1; c < n; c++) sum -= a[r, c] * x[c];
                x[r] = sum / a[r, r];
            }
            return true;
        }
    }
}
