using System;
using System.Numerics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// Replaces a device sample that is not tracked or not finite by that device's last good one, so encoders
    /// never see NaN. Before any good sample: the head stands at body height over the origin facing +Z, and a
    /// hand hangs beside the hips in front of the head's heading.
    /// </summary>
    sealed class DeviceHold
    {
        readonly TrackerPose[] m_Last = new TrackerPose[3];
        readonly bool[] m_Has = new bool[3];

        /// <summary>Bit (1 &lt;&lt; device) set for each device held in the last <see cref="Apply"/>.</summary>
        public int HeldMask { get; private set; }

        public void Reset()
        {
            Array.Clear(m_Has, 0, m_Has.Length);
            HeldMask = 0;
        }

        /// <summary>The usable poses of the frame's devices.</summary>
        public void Apply(in TrackerFrame frame, float bodySize, out TrackerPose head, out TrackerPose left, out TrackerPose right)
        {
            HeldMask = 0;
            head = Pick(frame.Head, 0, default);
            var heading = Heading.FromHead(head.Position, head.Rotation);
            left = Pick(frame.LeftHand, 1, Default(heading, -0.2f, bodySize));
            right = Pick(frame.RightHand, 2, Default(heading, 0.2f, bodySize));

            TrackerPose Pick(in TrackerPose pose, int device, TrackerPose fallback)
            {
                if (pose.IsTracked && IsFinite(pose))
                {
                    m_Last[device] = pose;
                    m_Has[device] = true;
                    return pose;
                }
                HeldMask |= 1 << device;
                if (m_Has[device]) return m_Last[device];
                return device == 0 ? new TrackerPose(new Vector3(0, bodySize, 0), Quaternion.Identity, false) : fallback;
            }
        }

        static TrackerPose Default(Heading heading, float side, float bodySize)
        {
            var local = new Vector3(side * bodySize, 0, 0.1f * bodySize);
            var position = heading.PointToWorld(local) + new Vector3(0, 0.5f * bodySize, 0);
            return new TrackerPose(position, heading.Rotation, false);
        }

        static bool IsFinite(in TrackerPose pose)
        {
            var p = pose.Position;
            var q = pose.Rotation;
            float sum = p.X + p.Y + p.Z + q.X + q.Y + q.Z + q.W;
            return !float.IsNaN(sum) && !float.IsInfinity(sum) && q.LengthSquared() > 1e-12f;
        }
    }
}
