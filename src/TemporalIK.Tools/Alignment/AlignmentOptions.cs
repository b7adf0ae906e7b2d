using System;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>How <see cref="RecordingAligner"/> correlates a tracker recording with a mocap take.</summary>
    public sealed class AlignmentOptions
    {
        /// <summary>Common rate both vertical tracks are resampled to for the fine correlation, Hz.</summary>
        public double Rate { get; set; } = 600;

        /// <summary>Rate of the first, coarse search over the whole window of lags, Hz.</summary>
        public double CoarseRate { get; set; } = 60;

        /// <summary>
        /// Largest distance, seconds, of the lag searched from the expected one (see <see cref="ExpectedStart"/>).
        /// </summary>
        public double MaxLag { get; set; } = 10;

        /// <summary>
        /// Where the recording's first sample is expected on the take's clock, seconds after the take's first frame
        /// (0: both were started together). The lag is searched within <see cref="MaxLag"/> of it.
        /// </summary>
        public double ExpectedStart { get; set; }

        /// <summary>Length of the chunks of the recording whose lags the clock model is fitted to, seconds.</summary>
        public double Chunk { get; set; } = 10;

        /// <summary>A chunk whose combined correlation peak is lower than this is not used for the clock
        /// model.</summary>
        public double MinPeak { get; set; } = 0.5;

        /// <summary>
        /// A chunk whose peak stands less than this above the best other peak (its sharpness) is not used.
        /// </summary>
        public double MinSharpness { get; set; } = 0.02;

        /// <summary>
        /// A change between neighbouring chunks' lags of more than this (after the drift) is a step: a stretch of the
        /// recording dropped (or repeated) without its times saying so. Seconds.
        /// </summary>
        public double StepThreshold { get; set; } = 0.005;

        /// <summary>Longest gap between two samples interpolated across, seconds; longer ones count as lost.</summary>
        public double MaxGap { get; set; } = 0.25;

        /// <summary>
        /// A device whose height varies by less than this standard deviation within a window (metres) tells nothing
        /// there and is left out of its correlation.
        /// </summary>
        public double FlatThreshold { get; set; } = 0.003;

        /// <summary>Throws an <see cref="ArgumentException"/> naming the first option out of range.</summary>
        public void Validate()
        {
            Positive(Rate, "--rate");
            Positive(CoarseRate, "the coarse rate");
            if (CoarseRate > Rate)
                throw new ArgumentException($"the coarse rate {CoarseRate} Hz exceeds --rate {Rate} Hz");
            Positive(MaxLag, "--max-lag");
            Positive(Chunk, "--chunk");
            Positive(StepThreshold, "the step threshold");
            Positive(MaxGap, "the longest interpolated gap");
            if (double.IsNaN(ExpectedStart) || double.IsInfinity(ExpectedStart))
                throw new ArgumentException($"--expected-start must be a number of seconds, found {ExpectedStart}");
            if (!(MinPeak >= -1 && MinPeak <= 1))
                throw new ArgumentException($"the least peak correlation must be in [-1, 1], found {MinPeak}");
        }

        static void Positive(double value, string what)
        {
            if (!(value > 0) || double.IsInfinity(value))
                throw new ArgumentException($"{what} must be a positive number, found {value}");
        }
    }
}
