using System;
using System.Numerics;

namespace TemporalIK.Core.Kinematics
{
    /// <summary>
    /// A double-precision quaternion for conversions whose rounding must not reach float precision twice.
    /// </summary>
    internal readonly struct QuaternionD
    {
        public readonly double X, Y, Z, W;

        public QuaternionD(double x, double y, double z, double w)
        {
            X = x; Y = y; Z = z; W = w;
        }

        public static QuaternionD Identity => new QuaternionD(0, 0, 0, 1);

        public static QuaternionD From(Quaternion q) => new QuaternionD(q.X, q.Y, q.Z, q.W);

        /// <summary>Rotation by <paramref name="radians"/> about axis 0 = X, 1 = Y, 2 = Z.</summary>
        public static QuaternionD AboutAxis(int axis, double radians)
        {
            double s = Math.Sin(radians * 0.5), c = Math.Cos(radians * 0.5);
            return axis == 0 ? new QuaternionD(s, 0, 0, c) : axis == 1 ? new QuaternionD(0, s, 0, c)
                : new QuaternionD(0, 0, s, c);
        }

        /// <summary>Hamilton product, as System.Numerics: apply b, then a.</summary>
        public static QuaternionD operator *(QuaternionD a, QuaternionD b) => new QuaternionD(
            a.W * b.X + a.X * b.W + a.Y * b.Z - a.Z * b.Y,
            a.W * b.Y - a.X * b.Z + a.Y * b.W + a.Z * b.X,
            a.W * b.Z + a.X * b.Y - a.Y * b.X + a.Z * b.W,
            a.W * b.W - a.X * b.X - a.Y * b.Y - a.Z * b.Z);

        /// <summary>The inverse of a unit quaternion.</summary>
        public QuaternionD Conjugate => new QuaternionD(-X, -Y, -Z, W);

        /// <summary>The quaternion's norm.</summary>
        public double Length => Math.Sqrt(X * X + Y * Y + Z * Z + W * W);

        /// <summary>The same rotation with W not negative (q and -q are one rotation).</summary>
        public QuaternionD WithPositiveW() => W < 0 ? new QuaternionD(-X, -Y, -Z, -W) : this;

        public QuaternionD Normalized()
        {
            double n = Math.Sqrt(X * X + Y * Y + Z * Z + W * W);
            return n > 0 ? new QuaternionD(X / n, Y / n, Z / n, W / n) : Identity;
        }

        public Quaternion ToQuaternion() => new Quaternion((float)X, (float)Y, (float)Z, (float)W);

        /// <summary>Element (row, column) of the rotation matrix acting on column vectors (v' = M v).</summary>
        public double Element(int row, int column)
        {
            switch (row * 3 + column)
            {
                case 0: return 1 - 2 * (Y * Y + Z * Z);
                case 1: return 2 * (X * Y - Z * W);
                case 2: return 2 * (X * Z + Y * W);
                case 3: return 2 * (X * Y + Z * W);
                case 4: return 1 - 2 * (X * X + Z * Z);
                case 5: return 2 * (Y * Z - X * W);
                case 6: return 2 * (X * Z - Y * W);
                case 7: return 2 * (Y * Z + X * W);
                default: return 1 - 2 * (X * X + Y * Y);
            }
        }
    }
}
