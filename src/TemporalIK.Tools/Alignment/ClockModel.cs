using System;
using System.Collections.Generic;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// The recording's clock on the take's: one rate for the whole recording and, between dropped stretches, one
    /// offset per segment (take time = segment offset + <see cref="Rate"/> · recording time).
    /// </summary>
    public sealed class ClockModel
    {
        /// <summary>A model of one rate and its segments in recording-time order.</summary>
        public ClockModel(double rate, IReadOnlyList<ClockSegment> segments)
        {
            if (!(rate > 0)) throw new ArgumentOutOfRangeException(nameof(rate), rate, "must be positive");
            if (segments == null || segments.Count == 0)
                throw new ArgumentException("a clock model needs at least one segment", nameof(segments));
            Rate = rate;
            Segments = segments;
        }

        /// <summary>Take seconds per recording second (1 for clocks that agree).</summary>
        public double Rate { get; }

        /// <summary>
        /// How fast the recording's clock runs against the take's, parts per million: positive when it runs fast
        /// (a recording second is shorter than a take second).
        /// </summary>
        public double RecordingClockPpm => (1 / Rate - 1) * 1e6;

        /// <summary>The segments in recording-time order.</summary>
        public IReadOnlyList<ClockSegment> Segments { get; }

        /// <summary>The segment holding recording time <paramref name="time"/> (the first or last outside
        /// them).</summary>
        public int SegmentOf(double time)
        {
            for (int s = 0; s < Segments.Count - 1; s++)
                if (time < Segments[s + 1].Start) return s;
            return Segments.Count - 1;
        }

        /// <summary>The take time of recording time <paramref name="time"/>.</summary>
        public double ToTake(double time) => Segments[SegmentOf(time)].Offset + Rate * time;

        /// <summary>
        /// The recording time showing take time <paramref name="takeTime"/>; false when no segment covers it (before
        /// the recording, after it, or in a dropped stretch).
        /// </summary>
        public bool TryToRecording(double takeTime, out double time)
        {
            foreach (var segment in Segments)
            {
                time = (takeTime - segment.Offset) / Rate;
                if (time >= segment.Start && time <= segment.End) return true;
            }
            time = double.NaN;
            return false;
        }
    }
}
