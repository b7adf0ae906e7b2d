using System;
using System.Numerics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// What <see cref="DeviceOffsetSolver.Solve"/> found: each device's offset on its joint with its residuals, and
    /// the transform from the joints' space (the mocap's) to the devices' tracking space.
    /// </summary>
    public sealed class DeviceOffsetSolution
    {
        readonly DeviceOffsetFit[] m_Fits;

        /// <summary>A solution of three fits (head, left, right) and the space transform.</summary>
        public DeviceOffsetSolution(DeviceOffsetFit[] fits, Quaternion spaceRotation, Vector3 spaceTranslation,
            bool spaceSolved)
        {
            if (fits == null || fits.Length != 3) throw new ArgumentException("expected three fits", nameof(fits));
            m_Fits = fits;
            SpaceRotation = spaceRotation;
            SpaceTranslation = spaceTranslation;
            SpaceSolved = spaceSolved;
        }

        /// <summary>The fit of <paramref name="device"/>, or null when it had no samples.</summary>
        public DeviceOffsetFit this[TrackerDevice device] => m_Fits[(int)device];

        /// <summary>The three offsets (identity for a device without samples).</summary>
        public DeviceOffsets Offsets
        {
            get
            {
                var offsets = new DeviceOffsets();
                for (int d = 0; d < 3; d++)
                    if (m_Fits[d] != null) offsets[(TrackerDevice)d] = m_Fits[d].Offset;
                return offsets;
            }
        }

        /// <summary>
        /// Rotation about +Y from the joints' space to the tracking space (tracking = rotation · joints +
        /// translation); identity when the spaces were taken as one.
        /// </summary>
        public Quaternion SpaceRotation { get; }

        /// <summary>Floor translation (y = 0) from the joints' space to the tracking space, metres.</summary>
        public Vector3 SpaceTranslation { get; }

        /// <summary>Whether the space transform was solved (false: the spaces were taken as one).</summary>
        public bool SpaceSolved { get; }

        /// <summary>The space rotation's angle about +Y, degrees in (-180, 180].</summary>
        public double SpaceYawDegrees
        {
            get
            {
                double a = 2 * Math.Atan2(SpaceRotation.Y, SpaceRotation.W) * 180 / Math.PI;
                return a > 180 ? a - 360 : a <= -180 ? a + 360 : a;
            }
        }
    }
}
