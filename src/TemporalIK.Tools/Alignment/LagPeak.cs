using System.Collections.Generic;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// The best lag of one stretch of a recording against a take: where the normalised cross-correlation of the
    /// devices' and their joints' vertical tracks peaks, and how much to trust it.
    /// </summary>
    public sealed class LagPeak
    {
        /// <summary>Take time minus recording time at the peak, seconds (sub-sample: parabolic
        /// interpolation).</summary>
        public double Lag { get; set; }

        /// <summary>The combined correlation at the peak: the mean of the devices' Pearson correlations.</summary>
        public double Peak { get; set; }

        /// <summary>
        /// How far the peak stands above the best other local maximum in the window of lags (the peak minus that
        /// maximum's correlation): near 0 for repetitive motion that matches at several lags.
        /// </summary>
        public double Sharpness { get; set; }

        /// <summary>Each device's correlation at the peak (head, left, right); NaN where the device was left
        /// out.</summary>
        public IReadOnlyList<double> DevicePeaks { get; set; }

        /// <summary>Devices that took part (their track moved enough and overlapped enough).</summary>
        public int Devices { get; set; }

        /// <summary>Why no peak was found ("flat", "no overlap"), or null.</summary>
        public string Problem { get; set; }

        /// <summary>Whether a peak was found.</summary>
        public bool Found => Problem == null;
    }
}
