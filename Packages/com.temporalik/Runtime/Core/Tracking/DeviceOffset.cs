using System.Numerics;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// Constant rigid placement of a device relative to the joint that carries it, in the joint's local
    /// frame: device position = joint position + joint rotation applied to <see cref="Position"/>; device
    /// rotation = joint rotation * <see cref="Rotation"/>.
    /// </summary>
    public struct DeviceOffset
    {
        public Vector3 Position;
        public Quaternion Rotation;

        public DeviceOffset(Vector3 position, Quaternion rotation)
        {
            Position = position;
            Rotation = rotation;
        }

        /// <summary>The device sits exactly at the joint, aligned with it.</summary>
        public static DeviceOffset Identity => new DeviceOffset(Vector3.Zero, Quaternion.Identity);

        /// <summary>The device's pose from the joint's global pose.</summary>
        public TrackerPose Apply(Vector3 jointPosition, Quaternion jointRotation) =>
            new TrackerPose(jointPosition + Vector3.Transform(Position, jointRotation), Quaternion.Normalize(jointRotation * Rotation));

        /// <summary>The joint's pose from the device's pose (the inverse of <see cref="Apply"/>).</summary>
        public void Remove(in TrackerPose device, out Vector3 jointPosition, out Quaternion jointRotation)
        {
            jointRotation = Quaternion.Normalize(device.Rotation * Quaternion.Conjugate(Rotation));
            jointPosition = device.Position - Vector3.Transform(Position, jointRotation);
        }
    }
}
