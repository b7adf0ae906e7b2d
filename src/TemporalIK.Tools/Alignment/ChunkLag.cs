namespace TemporalIK.Tools.Alignment
{
    /// <summary>One chunk of the recording, its lag, and what the clock model made of it.</summary>
    public sealed class ChunkLag
    {
        /// <summary>Index of the chunk from the recording's start.</summary>
        public int Index { get; set; }

        /// <summary>First recording time of the chunk, seconds (the recording's clock).</summary>
        public double Start { get; set; }

        /// <summary>End of the chunk, seconds (the recording's clock).</summary>
        public double End { get; set; }

        /// <summary>Middle of the chunk, seconds (the recording's clock).</summary>
        public double Centre => 0.5 * (Start + End);

        /// <summary>The chunk's correlation peak.</summary>
        public LagPeak Peak { get; set; }

        /// <summary>Whether the clock model was fitted to it (a confident peak, not an outlier).</summary>
        public bool Used { get; set; }

        /// <summary>The clock segment it was fitted to, -1 when not used.</summary>
        public int Segment { get; set; } = -1;

        /// <summary>Its lag minus the clock model's at its centre, seconds (NaN without a peak).</summary>
        public double Residual { get; set; } = double.NaN;

        /// <summary>Why it was not used, or null.</summary>
        public string Note { get; set; }
    }
}
