using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// How well one device's solved offset explains its samples (<see cref="DeviceOffsetSolver"/>): the offset, the
    /// samples used and left out, and the residuals between each recorded device pose and the pose the offset puts on
    /// the joint.
    /// </summary>
    public sealed class DeviceOffsetFit
    {
        /// <summary>A fit of <paramref name="offset"/> with its residual figures.</summary>
        public DeviceOffsetFit(TrackerDevice device, DeviceOffset offset, int samples, int rejected,
            double rmsPosition, double maxPosition, double rmsRotationDegrees, double maxRotationDegrees)
        {
            Device = device;
            Offset = offset;
            Samples = samples;
            Rejected = rejected;
            RmsPosition = rmsPosition;
            MaxPosition = maxPosition;
            RmsRotationDegrees = rmsRotationDegrees;
            MaxRotationDegrees = maxRotationDegrees;
        }

        /// <summary>The device.</summary>
        public TrackerDevice Device { get; }

        /// <summary>The device's placement on its joint (device = joint · offset).</summary>
        public DeviceOffset Offset { get; }

        /// <summary>Samples the offset was solved from.</summary>
        public int Samples { get; }

        /// <summary>Samples left out as outliers (far off the first solution).</summary>
        public int Rejected { get; }

        /// <summary>Root mean square distance between recorded and predicted device positions, metres.</summary>
        public double RmsPosition { get; }

        /// <summary>Largest such distance over the samples used, metres.</summary>
        public double MaxPosition { get; }

        /// <summary>Root mean square angle between recorded and predicted device rotations, degrees.</summary>
        public double RmsRotationDegrees { get; }

        /// <summary>Largest such angle over the samples used, degrees.</summary>
        public double MaxRotationDegrees { get; }
    }
}
