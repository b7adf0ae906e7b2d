using System;

namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Thresholds of <see cref="FootContactLabels"/>. Lengths are fractions of the body size (standing head height)
    /// and speeds body sizes per second, so one setting labels a child and a tall adult alike; times in seconds.
    /// </summary>
    [Serializable]
    public struct FootContactLabelSettings
    {
        /// <summary>
        /// A joint can touch down when it is at most this far above its local support height, in body sizes.
        /// </summary>
        public float HeightBand;

        /// <summary>A joint can touch down when it moves slower than this (3D speed), body sizes per second.</summary>
        public float Speed;

        /// <summary>
        /// Hysteresis: a contact ends when the joint rises above <see cref="HeightBand"/> or moves faster than
        /// <see cref="Speed"/> times this factor (1 or more).
        /// </summary>
        public float ReleaseFactor;

        /// <summary>Contacts shorter than this are dropped (labelled 0), seconds.</summary>
        public float MinContactSeconds;

        /// <summary>
        /// Length of each of the two half windows (before and after a frame) in which the joint's local support height
        /// is taken as a low percentile of its height, seconds. Longer than a foot's swing (so that on flat ground
        /// every half window holds some stance), shorter than a stand on a step or box.
        /// </summary>
        public float SupportWindowSeconds;

        /// <summary>
        /// The percentile (0 to 1) of the joint's height in a half window taken as its support height.
        /// </summary>
        public float SupportPercentile;

        /// <summary>
        /// The defaults: touch down within 0.03 body sizes of the support (about 5 cm) and slower than 0.15 body sizes
        /// per second (about 0.25 m/s, the figures <c>eval</c>'s skating has used), release at 1.5 times both,
        /// contacts of 0.1 s or longer, support from the 5th percentile of 0.75 s half windows.
        /// </summary>
        public static FootContactLabelSettings Default => new FootContactLabelSettings
        {
            HeightBand = 0.03f,
            Speed = 0.15f,
            ReleaseFactor = 1.5f,
            MinContactSeconds = 0.1f,
            SupportWindowSeconds = 0.75f,
            SupportPercentile = 0.05f,
        };

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first field out of range.</summary>
        public void Validate()
        {
            Positive(HeightBand, nameof(HeightBand));
            Positive(Speed, nameof(Speed));
            if (!(ReleaseFactor >= 1) || float.IsInfinity(ReleaseFactor))
                throw new ArgumentOutOfRangeException(nameof(ReleaseFactor), ReleaseFactor,
                    "must be 1 or more (release above the touch-down thresholds)");
            if (!(MinContactSeconds >= 0) || float.IsInfinity(MinContactSeconds))
                throw new ArgumentOutOfRangeException(nameof(MinContactSeconds), MinContactSeconds,
                    "must be finite and not negative");
            Positive(SupportWindowSeconds, nameof(SupportWindowSeconds));
            if (!(SupportPercentile >= 0 && SupportPercentile <= 1))
                throw new ArgumentOutOfRangeException(nameof(SupportPercentile), SupportPercentile,
                    "must be between 0 and 1");
        }

        static void Positive(float value, string name)
        {
            if (!(value > 0) || float.IsInfinity(value))
                throw new ArgumentOutOfRangeException(name, value, "must be positive and finite");
        }
    }
}
