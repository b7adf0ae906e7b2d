namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// A stretch of the recording on one linear clock: take time = <see cref="Offset"/> + rate · recording time, for
    /// recording times from <see cref="Start"/> to <see cref="End"/>.
    /// </summary>
    public sealed class ClockSegment
    {
        /// <summary>First recording time of the segment, seconds.</summary>
        public double Start { get; set; }

        /// <summary>Last recording time of the segment, seconds.</summary>
        public double End { get; set; }

        /// <summary>Take time at recording time 0 on this segment's line, seconds.</summary>
        public double Offset { get; set; }
    }
}
