namespace TemporalIK.Tools.Alignment
{
    /// <summary>A stretch without samples whose times show it (the clock went on): nothing to align, lost
    /// tracking.</summary>
    public sealed class RecordingGap
    {
        /// <summary>Time of the last sample before the gap, seconds (the recording's clock).</summary>
        public double Start { get; set; }

        /// <summary>Seconds between that sample and the next.</summary>
        public double Seconds { get; set; }
    }
}
