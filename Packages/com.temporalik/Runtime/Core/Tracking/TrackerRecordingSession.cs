using System.IO;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// Records a live <see cref="ITrackerSampleSource"/> frame by frame into a recording with a header: what the Unity
    /// <c>TrackerRecorder</c> runs, headless. Each frame's new samples are taken through a
    /// <see cref="TrackerSampleReader"/> (so other readers of the source lose nothing) into a
    /// <see cref="TrackerRecordingBuilder"/> (one increasing timeline when the source's motion starts over).
    /// </summary>
    /// <remarks><see cref="Update"/> allocates nothing until the reserved capacity is used up.</remarks>
    public sealed class TrackerRecordingSession
    {
        const int SamplesPerBatch = 16;

        readonly TrackerRecordingBuilder m_Builder = new TrackerRecordingBuilder();
        readonly TrackerSampleReader m_Reader = new TrackerSampleReader();
        readonly TrackerFrame[] m_Batch = new TrackerFrame[SamplesPerBatch];

        /// <summary>Whether samples are being recorded.</summary>
        public bool IsRecording => m_Builder.IsRecording;

        /// <summary>Samples recorded so far.</summary>
        public int SampleCount => m_Builder.Count;

        /// <summary>
        /// Forgets earlier samples and starts recording; the recording will carry <paramref name="header"/> (null:
        /// none), its display rate measured when it is 0.
        /// </summary>
        public void Start(TrackerRecordingHeader header = null,
            int capacity = TrackerRecordingBuilder.DefaultCapacity)
        {
            m_Reader.Forget();
            m_Builder.Header = header;
            m_Builder.Begin(capacity);
        }

        /// <summary>Takes this frame's new samples of <paramref name="source"/> (nothing when not recording).</summary>
        public void Update(ITrackerSampleSource source)
        {
            if (!m_Builder.IsRecording || source == null) return;
            if (m_Reader.Begin(source)) m_Builder.StartsOver();
            int n;
            while ((n = m_Reader.Read(m_Batch)) > 0)
                for (int i = 0; i < n; i++) m_Builder.Add(m_Batch[i]);
        }

        /// <summary>Stops and returns the recording, or null when nothing was recorded.</summary>
        public TrackerRecording Stop() => m_Builder.End();

        /// <summary>
        /// Stops and writes the recording to <paramref name="path"/> (its folder created); returns false when nothing
        /// was recorded (no file is written).
        /// </summary>
        public bool Stop(string path, bool trackedFlags = true)
        {
            var recording = Stop();
            if (recording == null) return false;
            var folder = Path.GetDirectoryName(path);
            if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
            recording.Write(path, trackedFlags);
            return true;
        }
    }
}
