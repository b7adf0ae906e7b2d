using System;
using System.Globalization;
using System.IO;
using TemporalIK.Core.Tracking;
using UnityEngine;

namespace TemporalIK.Unity
{
    /// <summary>
    /// Records a <see cref="TrackerSource"/> to the tracker recording CSV (time, then position and rotation of head,
    /// left and right hand in runtime space, and tracked flags), which the CLI predicts from and
    /// <see cref="RecordedTrackerSource"/> plays back. Samples are kept in memory (room for ten minutes at 90 Hz is
    /// reserved when recording first starts) and written when recording stops. When the source's motion starts over
    /// (a recording played back loops or is rewound, another source is assigned), the samples that follow go on one
    /// sample interval after the last one recorded, so times keep increasing and the file reads back. The file's header
    /// carries the take label, the calibration of <see cref="Driver"/> when recording starts (body size, arm span,
    /// device offsets), its model rate, the measured display rate and the devices' names
    /// (<see cref="TrackerRecordingHeader"/>), for <c>temporalik align</c> and training on your own data.
    /// </summary>
    [AddComponentMenu("Temporal IK/Tracker Recorder")]
    [HelpURL(HelpUrls.Api + "#trackerrecorder")]
    [DisallowMultipleComponent]
    public sealed class TrackerRecorder : MonoBehaviour
    {
        [SerializeField, Tooltip("The devices to record.")]
        TrackerSource m_Source;

        [SerializeField, Tooltip("File to write: relative paths are under Application.persistentDataPath.")]
        string m_FileName = "tracker-recording.csv";

        [SerializeField, Tooltip("Start recording when enabled.")]
        bool m_RecordOnEnable = false;

        [SerializeField, Tooltip("Write the head/left/right tracked flag columns.")]
        bool m_TrackedFlags = true;

        [SerializeField, Tooltip("Free-form label of the take, written in the file's header (what was recorded, " +
            "which mocap take goes with it).")]
        string m_Take = "";

        [SerializeField, Tooltip("The driver whose calibration and model rate the header records (optional).")]
        TemporalIKDriver m_Driver;

        readonly TrackerRecordingSession m_Recording = new TrackerRecordingSession();

        /// <summary>The devices to record.</summary>
        public TrackerSource Source
        {
            get => m_Source;
            set => m_Source = value;
        }

        /// <summary>File to write; relative paths are under <c>Application.persistentDataPath</c>.</summary>
        public string FileName
        {
            get => m_FileName;
            set
            {
                if (string.IsNullOrWhiteSpace(value))
                    throw new ArgumentException("a file name is needed", nameof(value));
                m_FileName = value;
            }
        }

        /// <summary>Free-form label of the take, written in the header.</summary>
        public string Take
        {
            get => m_Take;
            set => m_Take = value ?? "";
        }

        /// <summary>The driver whose calibration and model rate the header records, or null.</summary>
        public TemporalIKDriver Driver
        {
            get => m_Driver;
            set => m_Driver = value;
        }

        /// <summary>Whether samples are being recorded.</summary>
        public bool IsRecording => m_Recording.IsRecording;

        /// <summary>Samples recorded so far.</summary>
        public int SampleCount => m_Recording.SampleCount;

        /// <summary>Where <see cref="StopRecording"/> writes.</summary>
        public string OutputPath =>
            Path.IsPathRooted(m_FileName) ? m_FileName : Path.Combine(Application.persistentDataPath, m_FileName);

        /// <summary>
        /// Forgets earlier samples and starts recording; the header takes the driver's calibration as it is now.
        /// </summary>
        public void StartRecording() => m_Recording.Start(CreateHeader());

        /// <summary>Stops and writes the file; returns its path (null when nothing was recorded).</summary>
        public string StopRecording()
        {
            var path = OutputPath;
            return m_Recording.Stop(path, m_TrackedFlags) ? path : null;
        }

        /// <summary>The header a recording started now gets.</summary>
        public TrackerRecordingHeader CreateHeader()
        {
            var header = new TrackerRecordingHeader
            {
                Take = m_Take ?? "",
                StartedAt = DateTime.UtcNow.ToString("yyyy-MM-dd'T'HH:mm:ss'Z'", CultureInfo.InvariantCulture),
            };
            if (m_Source is XRTrackerSource xr)
            {
                const string tracking = "XR isTracked and trackingState (position and rotation tracked)";
                header.Head = new RecordedDevice { Name = xr.Head.isValid ? xr.Head.name : "", Tracking = tracking };
                header.LeftHand = new RecordedDevice
                {
                    Name = xr.LeftHand.isValid ? xr.LeftHand.name : "", Tracking = tracking,
                };
                header.RightHand = new RecordedDevice
                {
                    Name = xr.RightHand.isValid ? xr.RightHand.name : "", Tracking = tracking,
                };
            }
            else if (m_Source != null)
            {
                var device = new RecordedDevice
                {
                    Name = $"{m_Source.GetType().Name} on {m_Source.name}", Tracking = "as the source reports",
                };
                header.Head = device;
                header.LeftHand = device;
                header.RightHand = device;
            }
            if (m_Driver != null)
            {
                if (m_Driver.Pipeline != null) header.ModelRate = m_Driver.Pipeline.FrameRate;
                var calibration = m_Driver.Calibration;
                if (calibration != null)
                {
                    var offsets = new DeviceOffsets
                    {
                        Head = calibration.Head, LeftHand = calibration.LeftHand, RightHand = calibration.RightHand,
                    };
                    var profile = m_Driver.CalibrationProfile;
                    header.Calibration = new RecordedCalibration(calibration.BodySize, calibration.ArmSpan, offsets,
                        profile != null ? profile.CapturedAt : "", calibration.HipHeight);
                }
            }
            return header;
        }

        void OnEnable()
        {
            if (m_RecordOnEnable) StartRecording();
        }

        void OnDisable()
        {
            if (!m_Recording.IsRecording) return;
            int samples = m_Recording.SampleCount;
            var path = StopRecording();
            if (path != null)
                Debug.Log($"{name}: recording stopped when the component was disabled; " +
                          $"{samples} samples written to {path}", this);
        }

        void Update() => m_Recording.Update(m_Source);
    }
}
