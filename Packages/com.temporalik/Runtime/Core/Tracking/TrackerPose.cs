using System.Numerics;

namespace TemporalIK.Core.Tracking
{
    /// <summary>Pose of one device in runtime space, with whether the device reported it as tracked.</summary>
    public struct TrackerPose
    {
        public Vector3 Position;
        public Quaternion Rotation;
        public bool IsTracked;

        public TrackerPose(Vector3 position, Quaternion rotation, bool isTracked = true)
        {
            Position = position;
            Rotation = rotation;
            IsTracked = isTracked;
        }
    }
}
