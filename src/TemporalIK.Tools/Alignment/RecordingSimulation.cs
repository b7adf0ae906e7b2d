using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// How <see cref="RecordingSimulator"/> makes a tracker recording from a take: when it starts, its own clock
    /// (start,
    /// drift, stretches it drops), its sample rate, the devices' offsets on their joints, the tracking space's place
    /// on the mocap floor, and device noise.
    /// </summary>
    public sealed class RecordingSimulation
    {
        /// <summary>Samples per second of take time.</summary>
        public double Rate { get; set; } = 90;

        /// <summary>Take time of the first sample, seconds.</summary>
        public double Start { get; set; }

        /// <summary>Seconds of take time recorded (infinity: to the take's last frame).</summary>
        public double Duration { get; set; } = double.PositiveInfinity;

        /// <summary>The recording clock's reading at the first sample, seconds (e.g. a game engine's uptime).</summary>
        public double ClockStart { get; set; }

        /// <summary>How fast the recording clock runs against the take's, parts per million (positive: fast).</summary>
        public double ClockPpm { get; set; }

        /// <summary>
        /// Stretches the recorder loses with its clock stopped, so later times do not show them: each is the take
        /// time after <see cref="Start"/> it begins at, and its length, seconds.
        /// </summary>
        public List<(double At, double Seconds)> Drops { get; } = new List<(double At, double Seconds)>();

        /// <summary>Standard deviation of the position noise added to each device on each axis, metres.</summary>
        public double PositionNoise { get; set; }

        /// <summary>Standard deviation of the rotation noise of each device, degrees (about a random axis).</summary>
        public double RotationNoiseDegrees { get; set; }

        /// <summary>Where the devices sit on their joints.</summary>
        public DeviceOffsets Offsets { get; set; } = DeviceOffsets.Identity;

        /// <summary>Turn of the tracking space against the mocap's about +Y, degrees.</summary>
        public double SpaceYawDegrees { get; set; }

        /// <summary>Move of the tracking space against the mocap's on the floor, metres (y is ignored).</summary>
        public Vector3 SpaceMove { get; set; }

        /// <summary>Seed of the noise.</summary>
        public int Seed { get; set; } = 1;

        /// <summary>
        /// Write a header whose calibration holds the planted offsets (and the take's body size), as a recorder
        /// after a perfect T-pose would.
        /// </summary>
        public bool RecordCalibration { get; set; }
    }
}
