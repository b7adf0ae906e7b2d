using System;
using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// Solves the constant rigid offset of each device on its joint (device = joint · offset, the
    /// <see cref="DeviceOffset"/> convention) by least squares over many time-aligned pairs of a recorded device pose
    /// and the joint's pose (from motion capture worn at the same time), and, unless told the two share one space,
    /// the transform between the mocap's space and the devices' tracking space: a turn about +Y and a move on the
    /// floor (both systems are taken to have +Y up and the floor at y = 0, as the time alignment assumes).
    /// </summary>
    /// <remarks>
    /// Rotation: each sample gives the offset rotation conj(joint) · conj(space) · device; their normalised sum,
    /// each sign-aligned to the running sum, is the least-squares (chordal) mean. The space's turn is the one that
    /// makes those samples agree best, found on a 1-degree grid and refined by golden-section search. Translation: the
    /// offsets in their joints' frames and the floor move together solve one linear least-squares problem. Then
    /// samples far off the solution (over five times the median residual and over 2 cm or 5 degrees) are left out
    /// once and the offsets solved again. Offline: not for per-frame use.
    /// </remarks>
    public sealed class DeviceOffsetSolver
    {
        const double k_Degree = Math.PI / 180;

        readonly List<Sample>[] m_Samples = { new List<Sample>(), new List<Sample>(), new List<Sample>() };

        /// <summary>A solver; with <paramref name="sameSpace"/> the joints are taken to be in the tracking
        /// space.</summary>
        public DeviceOffsetSolver(bool sameSpace = false)
        {
            SameSpace = sameSpace;
        }

        /// <summary>Whether the joints are taken to be in the tracking space (no space transform solved).</summary>
        public bool SameSpace { get; }

        /// <summary>Samples added for <paramref name="device"/>.</summary>
        public int Count(TrackerDevice device) => m_Samples[(int)device].Count;

        /// <summary>
        /// Adds one time-aligned pair: the device's recorded pose and its joint's global pose at the same instant.
        /// An untracked or non-finite device pose is ignored; returns whether the pair was kept.
        /// </summary>
        public bool Add(TrackerDevice device, in TrackerPose pose, Vector3 jointPosition, Quaternion jointRotation)
        {
            if (!TrackerInputGuard.IsUsable(pose)) return false;
            if (!IsFinite(jointPosition) || !(jointRotation.LengthSquared() > 1e-12f)) return false;
            m_Samples[(int)device].Add(new Sample(pose.Position, Quaternion.Normalize(pose.Rotation), jointPosition,
                Quaternion.Normalize(jointRotation)));
            return true;
        }

        /// <summary>
        /// The offsets, their residuals and the space transform. Throws a <see cref="CalibrationException"/> when no
        /// device has samples or the motion cannot tell the offsets from the space transform.
        /// </summary>
        public DeviceOffsetSolution Solve()
        {
            int total = m_Samples[0].Count + m_Samples[1].Count + m_Samples[2].Count;
            if (total == 0)
                throw new CalibrationException("no tracked device samples to solve offsets from");
            var used = new bool[3][];
            for (int d = 0; d < 3; d++)
            {
                used[d] = new bool[m_Samples[d].Count];
                Array.Fill(used[d], true);
            }

            double yaw = SameSpace ? 0 : BestYaw(used);
            var rotations = new QuaternionD[3];
            var positions = new V[3];
            var translation = new V(0, 0, 0);
            SolveAt(yaw, used, rotations, positions, ref translation);

            // One pass of outlier rejection, then the final solve (the turn refined around the first).
            var rejected = new int[3];
            for (int d = 0; d < 3; d++) rejected[d] = Reject(d, yaw, rotations[d], positions[d], translation, used[d]);
            if (rejected[0] + rejected[1] + rejected[2] > 0)
            {
                if (!SameSpace) yaw = Refine(yaw, used, k_Degree);
                SolveAt(yaw, used, rotations, positions, ref translation);
            }

            var fits = new DeviceOffsetFit[3];
            for (int d = 0; d < 3; d++)
            {
                if (m_Samples[d].Count == 0) continue;
                Residuals(d, yaw, rotations[d], positions[d], translation, used[d], out double rmsP, out double maxP,
                    out double rmsR, out double maxR, out int n);
                var offset = new DeviceOffset(positions[d].ToVector3(), rotations[d].ToQuaternion());
                fits[d] = new DeviceOffsetFit((TrackerDevice)d, offset, n, rejected[d], rmsP, maxP, rmsR / k_Degree,
                    maxR / k_Degree);
            }
            return new DeviceOffsetSolution(fits, QuaternionD.AboutAxis(1, yaw).ToQuaternion(), translation.ToVector3(),
                !SameSpace);
        }

        // ---- rotation
        // ------------------------------------------------------------------------------------------------

        // The space turn: the best of a 1-degree grid, refined.
        double BestYaw(bool[][] used)
        {
            double best = 0, bestScore = double.NegativeInfinity;
            for (int i = 0; i < 360; i++)
            {
                double yaw = (i - 180) * k_Degree;
                double score = RotationScore(yaw, used);
                if (score > bestScore)
                {
                    bestScore = score;
                    best = yaw;
                }
            }
            return Refine(best, used, k_Degree);
        }

        double Refine(double centre, bool[][] used, double halfWidth)
        {
            double a = centre - halfWidth, b = centre + halfWidth;
            double ratio = (Math.Sqrt(5) - 1) / 2;
            double c = b - ratio * (b - a), d = a + ratio * (b - a);
            double fc = RotationScore(c, used), fd = RotationScore(d, used);
            for (int i = 0; i < 60 && b - a > 1e-10; i++)
            {
                if (fc > fd)
                {
                    b = d;
                    d = c;
                    fd = fc;
                    c = b - ratio * (b - a);
                    fc = RotationScore(c, used);
                }
                else
                {
                    a = c;
                    c = d;
                    fc = fd;
                    d = a + ratio * (b - a);
                    fd = RotationScore(d, used);
                }
            }
            return 0.5 * (a + b);
        }

        // How well the samples agree on one offset rotation per device under a space turn: the length of each
        // device's sign-aligned sum over its sample count (1 when all agree).
        double RotationScore(double yaw, bool[][] used)
        {
            var inverse = QuaternionD.AboutAxis(1, -yaw);
            double score = 0;
            int count = 0;
            for (int d = 0; d < 3; d++)
            {
                var sum = MeanRotation(d, inverse, used[d], out int n, normalise: false);
                score += sum.Length;
                count += n;
            }
            return count > 0 ? score / count : 0;
        }

        QuaternionD MeanRotation(int device, QuaternionD inverseSpace, bool[] used, out int n, bool normalise = true)
        {
            var samples = m_Samples[device];
            double x = 0, y = 0, z = 0, w = 0;
            n = 0;
            for (int i = 0; i < samples.Count; i++)
            {
                if (!used[i]) continue;
                var s = samples[i];
                var r = s.JointRotation.Conjugate * (inverseSpace * s.DeviceRotation);
                bool flip = x * r.X + y * r.Y + z * r.Z + w * r.W < 0;
                double sign = flip ? -1 : 1;
                x += sign * r.X;
                y += sign * r.Y;
                z += sign * r.Z;
                w += sign * r.W;
                n++;
            }
            var sum = new QuaternionD(x, y, z, w);
            return normalise ? sum.Normalized().WithPositiveW() : sum;
        }

        // ---- translation -------------------------------------------------------------------------------------------

        void SolveAt(double yaw, bool[][] used, QuaternionD[] rotations, V[] positions, ref V translation)
        {
            var inverse = QuaternionD.AboutAxis(1, -yaw);
            for (int d = 0; d < 3; d++)
                rotations[d] = m_Samples[d].Count > 0 ? MeanRotation(d, inverse, used[d], out _) : QuaternionD.Identity;

            // Unknowns: the floor move (x, z) unless the spaces are one, then each device's offset position (x, y, z).
            // Each sample: conj(space) · (device - move) = joint + joint rotation · offset.
            int shift = SameSpace ? 0 : 2, size = shift + 9;
            var normal = new double[size, size];
            var rhs = new double[size];
            var row = new double[size];
            for (int d = 0; d < 3; d++)
            {
                var samples = m_Samples[d];
                for (int i = 0; i < samples.Count; i++)
                {
                    if (!used[d][i]) continue;
                    var s = samples[i];
                    var b = Rotate(inverse, s.DevicePosition) - s.JointPosition;
                    for (int axis = 0; axis < 3; axis++)
                    {
                        Array.Clear(row, 0, size);
                        if (!SameSpace)
                        {
                            // The move (x, z) turned into the joints' space: conj(space) · move.
                            row[0] = inverse.Element(axis, 0);
                            row[1] = inverse.Element(axis, 2);
                        }
                        for (int k = 0; k < 3; k++) row[shift + 3 * d + k] = s.JointRotation.Element(axis, k);
                        double target = b[axis];
                        for (int r = 0; r < size; r++)
                        {
                            if (row[r] == 0) continue;
                            rhs[r] += row[r] * target;
                            for (int c = 0; c < size; c++) normal[r, c] += row[r] * row[c];
                        }
                    }
                }
            }
            // A device without samples keeps a zero offset: pin its unknowns.
            for (int d = 0; d < 3; d++)
                if (Used(used[d]) == 0)
                    for (int k = 0; k < 3; k++) normal[shift + 3 * d + k, shift + 3 * d + k] = 1;
            if (!LinearSystem.TrySolve(normal, rhs, 1e-9, out var u))
                throw new CalibrationException(
                    "the motion cannot tell the device offsets from the move between the mocap space and the " +
                    "tracking space (the devices hardly turn); record more turning, or take the two spaces as one");
            translation = SameSpace ? new V(0, 0, 0) : new V(u[0], 0, u[1]);
            for (int d = 0; d < 3; d++)
                positions[d] = new V(u[shift + 3 * d], u[shift + 3 * d + 1], u[shift + 3 * d + 2]);
        }

        static int Used(bool[] used)
        {
            int n = 0;
            foreach (bool u in used)
                if (u) n++;
            return n;
        }

        // ---- residuals ---------------------------------------------------------------------------------------------

        void Errors(in Sample s, QuaternionD space, QuaternionD rotation, V position, V translation,
            out double distance,
            out double angle)
        {
            var predicted = Rotate(space, s.JointPosition + Rotate(s.JointRotation, position)) + translation;
            distance = (predicted - s.DevicePosition).Length;
            var r = (space * s.JointRotation * rotation).Conjugate * s.DeviceRotation;
            double v = Math.Sqrt(r.X * r.X + r.Y * r.Y + r.Z * r.Z);
            angle = 2 * Math.Atan2(v, Math.Abs(r.W));
        }

        int Reject(int device, double yaw, QuaternionD rotation, V position, V translation, bool[] used)
        {
            var samples = m_Samples[device];
            if (samples.Count < 10) return 0;
            var space = QuaternionD.AboutAxis(1, yaw);
            var distances = new double[samples.Count];
            var angles = new double[samples.Count];
            for (int i = 0; i < samples.Count; i++)
                Errors(samples[i], space, rotation, position, translation, out distances[i], out angles[i]);
            double distanceLimit = Math.Max(5 * Median(distances), 0.02);
            double angleLimit = Math.Max(5 * Median(angles), 5 * k_Degree);
            int rejected = 0;
            for (int i = 0; i < samples.Count; i++)
            {
                if (distances[i] <= distanceLimit && angles[i] <= angleLimit) continue;
                used[i] = false;
                rejected++;
            }
            // Never leave a device with too few samples to mean anything: keep them all instead.
            if (samples.Count - rejected < samples.Count / 2)
            {
                Array.Fill(used, true);
                return 0;
            }
            return rejected;
        }

        static double Median(double[] values)
        {
            var sorted = (double[])values.Clone();
            Array.Sort(sorted);
            return sorted[sorted.Length / 2];
        }

        void Residuals(int device, double yaw, QuaternionD rotation, V position, V translation, bool[] used,
            out double rmsPosition, out double maxPosition, out double rmsAngle, out double maxAngle, out int n)
        {
            var samples = m_Samples[device];
            var space = QuaternionD.AboutAxis(1, yaw);
            double sumP = 0, sumR = 0;
            maxPosition = maxAngle = 0;
            n = 0;
            for (int i = 0; i < samples.Count; i++)
            {
                if (!used[i]) continue;
                Errors(samples[i], space, rotation, position, translation, out double distance, out double angle);
                sumP += distance * distance;
                sumR += angle * angle;
                maxPosition = Math.Max(maxPosition, distance);
                maxAngle = Math.Max(maxAngle, angle);
                n++;
            }
            rmsPosition = n > 0 ? Math.Sqrt(sumP / n) : 0;
            rmsAngle = n > 0 ? Math.Sqrt(sumR / n) : 0;
        }

        static bool IsFinite(Vector3 v) =>
            !float.IsNaN(v.X) && !float.IsInfinity(v.X) && !float.IsNaN(v.Y) && !float.IsInfinity(v.Y)
            && !float.IsNaN(v.Z) && !float.IsInfinity(v.Z);

        // ---- double-precision maths
        // ----------------------------------------------------------------------------------

        readonly struct Sample
        {
            public readonly V DevicePosition;
            public readonly QuaternionD DeviceRotation;
            public readonly V JointPosition;
            public readonly QuaternionD JointRotation;

            public Sample(Vector3 devicePosition, Quaternion deviceRotation, Vector3 jointPosition,
                Quaternion jointRotation)
            {
                DevicePosition = new V(devicePosition);
                DeviceRotation = QuaternionD.From(deviceRotation);
                JointPosition = new V(jointPosition);
                JointRotation = QuaternionD.From(jointRotation);
            }
        }

        readonly struct V
        {
            public readonly double X, Y, Z;

            public V(double x, double y, double z)
            {
                X = x;
                Y = y;
                Z = z;
            }

            public V(Vector3 v) : this(v.X, v.Y, v.Z)
            {
            }

            public double this[int axis] => axis == 0 ? X : axis == 1 ? Y : Z;

            public double Length => Math.Sqrt(X * X + Y * Y + Z * Z);

            public static V operator +(V a, V b) => new V(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

            public static V operator -(V a, V b) => new V(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

            public Vector3 ToVector3() => new Vector3((float)X, (float)Y, (float)Z);
        }

        static V Rotate(QuaternionD q, V v) => new V(
            q.Element(0, 0) * v.X + q.Element(0, 1) * v.Y + q.Element(0, 2) * v.Z,
            q.Element(1, 0) * v.X + q.Element(1, 1) * v.Y + q.Element(1, 2) * v.Z,
            q.Element(2, 0) * v.X + q.Element(2, 1) * v.Y + q.Element(2, 2) * v.Z);
    }
}
