namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// A step in the lag between two clock segments: the recording lost (or, negative, repeated) a stretch of time
    /// that its sample times do not show.
    /// </summary>
    public sealed class DroppedStretch
    {
        /// <summary>Recording time where the step is located, seconds.</summary>
        public double RecordingTime { get; set; }

        /// <summary>Take time of the first moment missing from the recording, seconds.</summary>
        public double TakeTime { get; set; }

        /// <summary>Seconds lost (the lag after minus the lag before); negative when time repeats.</summary>
        public double Seconds { get; set; }
    }
}
