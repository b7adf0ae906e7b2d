namespace TemporalIK.Core.Tracking
{
    /// <summary>The three tracked devices, in the order every recording and feature layout uses.</summary>
    public enum TrackerDevice
    {
        Head = 0,
        LeftHand = 1,
        RightHand = 2,
    }
}
