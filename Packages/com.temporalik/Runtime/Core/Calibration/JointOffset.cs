using System.Numerics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// The constant rigid transform from a tracked device to the body joint it stands for, in the device's frame (what a
    /// calibration measures; <see cref="Tracking.DeviceOffset"/> is the converse, the device's placement on its joint, as
    /// training data and the tracker synthesiser use it):
    /// joint position = device position + device rotation · <see cref="Position"/>, joint rotation = device
    /// rotation · <see cref="Rotation"/>.
    /// </summary>
    public struct JointOffset
    {
        /// <summary>Joint position relative to the device, in the device's frame, metres.</summary>
        public Vector3 Position;

        /// <summary>Joint rotation relative to the device.</summary>
        public Quaternion Rotation;

        public JointOffset(Vector3 position, Quaternion rotation)
        {
            Position = position;
            Rotation = rotation;
        }

        /// <summary>No offset: the device is the joint.</summary>
        public static JointOffset Identity => new JointOffset(Vector3.Zero, Quaternion.Identity);

        /// <summary>The joint pose for a device pose; the tracked flag is kept.</summary>
        public TrackerPose Apply(in TrackerPose device) => new TrackerPose(
            device.Position + Vector3.Transform(Position, device.Rotation),
            Quaternion.Normalize(device.Rotation * Rotation),
            device.IsTracked);

        /// <summary>The offset that maps <paramref name="device"/> onto <paramref name="joint"/>.</summary>
        public static JointOffset Between(in TrackerPose device, Vector3 jointPosition, Quaternion jointRotation)
        {
            var inverse = Quaternion.Conjugate(Quaternion.Normalize(device.Rotation));
            return new JointOffset(
                Vector3.Transform(jointPosition - device.Position, inverse),
                Quaternion.Normalize(inverse * jointRotation));
        }
    }
}
