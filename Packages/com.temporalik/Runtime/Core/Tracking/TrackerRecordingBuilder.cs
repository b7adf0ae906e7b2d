using System;
using System.Collections.Generic;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// Collects samples into a <see cref="TrackerRecording"/> while recording, on one increasing timeline: when the
    /// source's motion starts over (a recording played back loops or is rewound, another source is read) its times may
    /// go back, and the samples that follow are moved to go on one sample interval after the last one recorded. Holds
    /// no memory until <see cref="Begin"/>.
    /// </summary>
    /// <remarks>
    /// Times otherwise stay the source's. A sample whose time (after the move) is not later than the previous one is
    /// dropped and counted, so the file always reads back. <see cref="Add"/> allocates nothing until more samples come
    /// than the capacity reserved by <see cref="Begin"/>.
    /// </remarks>
    public sealed class TrackerRecordingBuilder
    {
        /// <summary>Samples reserved by default: ten minutes at 90 Hz.</summary>
        public const int DefaultCapacity = 54000;

        // A guess at the sample interval before two samples have shown it: a 90 Hz headset.
        const double k_FallbackInterval = 1.0 / 90;

        List<TrackerFrame> m_Frames;
        double m_Offset;
        double m_Interval = k_FallbackInterval;
        bool m_Rebase;

        /// <summary>Whether samples are being collected (between <see cref="Begin"/> and <see cref="End"/>).</summary>
        public bool IsRecording { get; private set; }

        /// <summary>Samples collected since <see cref="Begin"/>.</summary>
        public int Count => m_Frames?.Count ?? 0;

        /// <summary>Samples room is reserved for (0 until the first <see cref="Begin"/>).</summary>
        public int Capacity => m_Frames?.Capacity ?? 0;

        /// <summary>
        /// The header the recording gets (take, rates, devices, calibration), or null for a file without one. Set it
        /// before <see cref="End"/>; <see cref="End"/> gives the recording a copy, with
        /// <see cref="TrackerRecordingHeader.DisplayRate"/> measured from the samples when it is 0.
        /// </summary>
        public TrackerRecordingHeader Header { get; set; }

        /// <summary>Samples dropped because their time did not increase.</summary>
        public int DroppedSamples { get; private set; }

        /// <summary>Times the motion started over during this recording (<see cref="StartsOver"/>).</summary>
        public int Restarts { get; private set; }

        /// <summary>
        /// Forgets earlier samples and starts collecting, with room for <paramref name="capacity"/> samples.
        /// </summary>
        public void Begin(int capacity = DefaultCapacity)
        {
            if (capacity < 0) throw new ArgumentOutOfRangeException(nameof(capacity), capacity, "must not be negative");
            if (m_Frames == null) m_Frames = new List<TrackerFrame>(capacity);
            else
            {
                m_Frames.Clear();
                if (m_Frames.Capacity < capacity) m_Frames.Capacity = capacity;
            }
            m_Offset = 0;
            m_Interval = k_FallbackInterval;
            m_Rebase = false;
            DroppedSamples = 0;
            Restarts = 0;
            IsRecording = true;
        }

        /// <summary>
        /// The source's motion starts over: the next sample goes on one sample interval after the last one recorded.
        /// </summary>
        public void StartsOver()
        {
            if (!IsRecording) return;
            m_Rebase = Count > 0;
            if (m_Rebase) Restarts++;
        }

        /// <summary>
        /// Adds a sample (its time in the source's clock). Returns false when it was dropped or nothing is being
        /// recorded.
        /// </summary>
        public bool Add(in TrackerFrame sample)
        {
            if (!IsRecording) return false;
            if (double.IsNaN(sample.Time) || double.IsInfinity(sample.Time))
            {
                DroppedSamples++;
                return false;
            }
            int count = m_Frames.Count;
            if (m_Rebase)
            {
                m_Offset = m_Frames[count - 1].Time + m_Interval - sample.Time;
                m_Rebase = false;
            }
            var frame = sample;
            frame.Time += m_Offset;
            if (count > 0)
            {
                double gap = frame.Time - m_Frames[count - 1].Time;
                if (!(gap > 0))
                {
                    DroppedSamples++;
                    return false;
                }
                m_Interval = gap;
            }
            m_Frames.Add(frame);
            return true;
        }

        /// <summary>
        /// Stops collecting and returns the recording (a copy of the samples), or null when none were collected.
        /// </summary>
        public TrackerRecording End()
        {
            if (!IsRecording) return null;
            IsRecording = false;
            if (m_Frames.Count == 0) return null;
            var recording = new TrackerRecording(m_Frames);
            if (Header != null)
            {
                recording.Header = Header.Clone();
                if (!(Header.DisplayRate > 0)) recording.Header.DisplayRate = MeasuredRate(m_Frames);
            }
            return recording;
        }

        /// <summary>
        /// The rate samples came at: one over the median interval between samples (so a pause or a loss does not
        /// lower it), rounded to 0.01 Hz; 0 for fewer than two samples.
        /// </summary>
        public static double MeasuredRate(IReadOnlyList<TrackerFrame> frames)
        {
            if (frames.Count < 2) return 0;
            var intervals = new double[frames.Count - 1];
            for (int i = 1; i < frames.Count; i++) intervals[i - 1] = frames[i].Time - frames[i - 1].Time;
            Array.Sort(intervals);
            double median = intervals.Length % 2 == 1 ? intervals[intervals.Length / 2]
                : 0.5 * (intervals[intervals.Length / 2 - 1] + intervals[intervals.Length / 2]);
            return median > 0 ? Math.Round(1 / median, 2) : 0;
        }
    }
}
