namespace TemporalIK.Core.Tracking
{
    /// <summary>One sample of all three devices at a time in seconds. A value type: per-frame paths copy, never allocate.</summary>
    public struct TrackerFrame
    {
        public double Time;
        public TrackerPose Head;
        public TrackerPose LeftHand;
        public TrackerPose RightHand;

        public TrackerPose this[TrackerDevice device]
        {
            get => device == TrackerDevice.Head ? Head : device == TrackerDevice.LeftHand ? LeftHand : RightHand;
            set
            {
                if (device == TrackerDevice.Head) Head = value;
                else if (device == TrackerDevice.LeftHand) LeftHand = value;
                else RightHand = value;
            }
        }
    }
}
