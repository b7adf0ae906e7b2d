using System;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Inference.Batching;
using UnityEngine;
using UnityEngine.Serialization;

namespace TemporalIK.Unity
{
    /// <summary>
    /// Turns head and hand tracking into a full-body pose every frame, through one <see cref="LivePosePipeline"/>
    /// (the model from a <see cref="PoseModelAsset"/>, run at its own tick rate whatever the frame rate; the wearer's
    /// calibration from a <see cref="CalibrationProfile"/> or a T-pose capture at run time; warm-up, smoothing and
    /// post-processing), the same pipeline each <see cref="CrowdAvatar"/> runs. The pose it exposes is in tracking
    /// space; a <see cref="HumanoidPoseApplier"/> or <see cref="SkeletonView"/> shows it.
    /// </summary>
    /// <remarks>
    /// The pose shown is the body one model tick (20 ms at 50 Hz) before the newest sample, interpolated between the
    /// last two ticks: the network's output is never extrapolated. A frame allocates nothing; loading the model and
    /// changing the calibration do. Without ONNX Runtime natives for the platform it logs one error and disables
    /// itself.
    /// </remarks>
    [AddComponentMenu("Temporal IK/Temporal IK Driver")]
    [HelpURL(HelpUrls.Api + "#temporalikdriver")]
    [DisallowMultipleComponent]
    public sealed class TemporalIKDriver : LivePoseSource
    {
        [SerializeField, Tooltip("The pose model (.onnx imported as a Pose Model Asset).")]
        PoseModelAsset m_Model;

        [SerializeField, Tooltip("Where the head and hand poses come from: an XR Tracker Source or a Recorded " +
            "Tracker Source.")]
        TrackerSource m_TrackerSource;

        [SerializeField, Tooltip("The wearer's calibration; without one, devices count as joints and the body is the " +
            "model's reference size.")]
        CalibrationProfile m_Calibration;

        [SerializeField, Tooltip("The transform the device poses are relative to (the XR Origin's Camera Offset); " +
            "world space when empty.")]
        Transform m_TrackingSpace;

        [SerializeField]
        [Tooltip("Hide the first ticks after a start (rest pose under the head, then a fade) while the network's " +
                 "state fills from zero.")]
        bool m_HideWarmUp = true;

        [SerializeField, Tooltip("Smooth the pose with a One Euro filter: less jitter when still, little lag when " +
            "moving.")]
        bool m_Smoothing = true;

        [SerializeField, FormerlySerializedAs("m_SmoothingCutoff")]
        [Tooltip("Smoothing cut-off when still (the One Euro filter's minimum cut-off), Hz: lower is smoother and " +
            "lags more.")]
        float m_SmoothingMinCutoff = 1.5f;

        [SerializeField, Tooltip("How fast the cut-off rises with joint speed: higher lags less in fast motion.")]
        float m_SmoothingBeta = 0.5f;

        [SerializeField, Tooltip("Post-processing of the network's pose: smoothing in the headset's frame, head and " +
            "hands pinned to the devices, grounded feet (Documentation~/post-processing.md). Its smoothing, when on, " +
                "replaces the One Euro smoothing above.")]
        PoseProcessorSettings m_PostProcessing = PoseProcessorSettings.Default;

        [SerializeField, Tooltip("Lock each foot where it was planted while it is in contact: the model's contact " +
            "outputs decide when it has them, else the foot's height and speed. Off: the grounding only keeps the " +
            "feet above the floor. Overrides the Foot Locking field of Post Processing.")]
        bool m_FootLocking = true;

        LivePosePipeline m_Pipeline;
        BodyCalibration m_Body;
        TPoseCalibrationSettings m_CalibrationSettings = TPoseCalibrationSettings.Default;
        Action<BodyCalibration> m_OnCalibrated;
        Action<string> m_OnCalibrationFailed;

        /// <summary>Raised when a run-time T-pose calibration succeeds; the driver already uses the result.</summary>
        public event Action<BodyCalibration> Calibrated;

        /// <summary>Raised when a run-time T-pose calibration fails, with what the user should fix.</summary>
        public event Action<string> CalibrationFailed;

        /// <summary>The pose model. Setting it reloads the pipeline (allocates).</summary>
        public PoseModelAsset Model
        {
            get => m_Model;
            set
            {
                m_Model = value;
                if (isActiveAndEnabled) Load();
            }
        }

        /// <summary>Where the head and hand poses come from; another source starts the motion afresh.</summary>
        public TrackerSource TrackerSource
        {
            get => m_TrackerSource;
            set => m_TrackerSource = value;
        }

        /// <summary>The saved calibration in use; setting it applies it (allocates the scaled skeleton).</summary>
        public CalibrationProfile CalibrationProfile
        {
            get => m_Calibration;
            set
            {
                m_Calibration = value;
                Calibration = value != null ? value.ToBodyCalibration() : null;
            }
        }

        /// <summary>
        /// The calibration in use (offsets and body size), or null for none. Setting it applies it at once and starts
        /// the motion afresh; it does not change <see cref="CalibrationProfile"/>.
        /// </summary>
        public BodyCalibration Calibration
        {
            get => m_Body;
            set
            {
                m_Body = value;
                if (m_Pipeline == null) return;
                m_Pipeline.Calibration = value;
                Restart();
            }
        }

        /// <summary>Priors and tolerances of run-time T-pose calibration.</summary>
        public TPoseCalibrationSettings CalibrationSettings
        {
            get => m_CalibrationSettings;
            set => m_CalibrationSettings = value;
        }

        /// <summary>Whether the first ticks after a start are hidden (applies from the next start).</summary>
        public bool HideWarmUp
        {
            get => m_HideWarmUp;
            set
            {
                m_HideWarmUp = value;
                ApplySettings();
            }
        }

        /// <summary>Whether the pose is smoothed (One Euro filter per joint).</summary>
        public bool Smoothing
        {
            get => m_Smoothing;
            set
            {
                m_Smoothing = value;
                ApplySettings();
            }
        }

        /// <summary>Smoothing cut-off when still, Hz (positive).</summary>
        public float SmoothingMinCutoff
        {
            get => m_SmoothingMinCutoff;
            set
            {
                if (!(value > 0) || float.IsInfinity(value))
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        "the cut-off must be positive and finite");
                m_SmoothingMinCutoff = value;
                ApplySettings();
            }
        }

        /// <summary>How fast the smoothing cut-off rises with joint speed (0 or more).</summary>
        public float SmoothingBeta
        {
            get => m_SmoothingBeta;
            set
            {
                if (!(value >= 0) || float.IsInfinity(value))
                    throw new ArgumentOutOfRangeException(nameof(value), value, "beta must be finite and not negative");
                m_SmoothingBeta = value;
                ApplySettings();
            }
        }

        /// <summary>
        /// Whether feet are locked while in contact (by the model's contacts when it has them); off, the grounding only
        /// keeps them above the floor.
        /// </summary>
        public bool FootLocking
        {
            get => m_FootLocking;
            set
            {
                m_FootLocking = value;
                ApplySettings();
            }
        }

        /// <summary>The tracking space transform (null: world).</summary>
        public Transform TrackingSpace
        {
            get => m_TrackingSpace;
            set => m_TrackingSpace = value;
        }

        /// <summary>
        /// The pipeline, once the model is loaded: metadata, tracking status, warm-up, ticks and fault counts.
        /// </summary>
        public override LivePosePipeline Pipeline => m_Pipeline;

        /// <summary>Whether a T-pose is being captured.</summary>
        public bool IsCalibrating => m_Pipeline != null && m_Pipeline.IsCalibrating;

        /// <summary>How much of the T-pose hold is done, 0..1.</summary>
        public float CalibrationProgress => m_Pipeline?.CalibrationProgress ?? 0f;

        /// <inheritdoc/>
        public override Transform PoseSpace => m_TrackingSpace;

        /// <inheritdoc />
        public override bool LegsLeftToApp => m_PostProcessing.BodyMode == BodyMode.UpperBody;

        /// <summary>
        /// Starts a T-pose capture: once the user has held still for <paramref name="holdSeconds"/>, the devices'
        /// mean pose is calibrated and used, and <see cref="Calibrated"/> or <see cref="CalibrationFailed"/> is raised.
        /// </summary>
        public void BeginCalibration(double holdSeconds = 1.0, float tolerance = 0.03f)
        {
            if (m_Pipeline == null)
            {
                CalibrationFailed?.Invoke("the driver has no model loaded, so it reads no samples to calibrate from");
                return;
            }
            m_Pipeline.BeginCalibration(holdSeconds, tolerance, m_CalibrationSettings);
        }

        /// <summary>Abandons a T-pose capture.</summary>
        public void CancelCalibration() => m_Pipeline?.CancelCalibration();

        /// <summary>Forgets the motion so far (recurrent state, previous samples), e.g. after a teleport.</summary>
        public void Restart()
        {
            m_Pipeline?.Restart();
            Shown(false);
        }

        void OnValidate()
        {
            m_SmoothingMinCutoff = Mathf.Max(0.01f, m_SmoothingMinCutoff);
            m_SmoothingBeta = Mathf.Max(0f, m_SmoothingBeta);
            try
            {
                m_PostProcessing.Validate();
                ApplySettings();
            }
            catch (ArgumentOutOfRangeException e)
            {
                Debug.LogWarning($"{name}: post-processing setting out of range: {e.Message}", this);
            }
        }

        void OnEnable() => Load();

        void OnDisable() => Unload();

        /// <summary>The pipeline's settings from the serialized fields.</summary>
        AvatarSettings Settings()
        {
            var settings = AvatarSettings.Default;
            if (!m_HideWarmUp) settings.WarmUpHoldTicks = settings.WarmUpFadeTicks = 0;
            settings.Smoothing = m_Smoothing;
            settings.SmoothingMinCutoff = m_SmoothingMinCutoff;
            settings.SmoothingBeta = m_SmoothingBeta;
            var post = m_PostProcessing;
            post.FootLocking = m_FootLocking;
            settings.PostProcessing = post.AnyStage;
            settings.PostProcessingSettings = post;
            // a local source: its samples are read as they come, in the display's clock
            settings.InterpolationDelay = 0;
            return settings;
        }

        // Settings changed in play: the pipeline takes them without starting over (the warm-up from the next start).
        void ApplySettings()
        {
            if (m_Pipeline == null) return;
            var s = Settings();
            m_Pipeline.WarmUpHoldTicks = s.WarmUpHoldTicks;
            m_Pipeline.WarmUpFadeTicks = s.WarmUpFadeTicks;
            m_Pipeline.Smoothing = s.Smoothing;
            m_Pipeline.Filter.MinCutoff = s.SmoothingMinCutoff;
            m_Pipeline.Filter.Beta = s.SmoothingBeta;
            m_Pipeline.PostProcessor.Settings = s.PostProcessingSettings;
            m_Pipeline.PostProcessing = s.PostProcessing;
        }

        void Load()
        {
            Unload();
            if (m_Model == null)
            {
                Debug.LogWarning($"{name}: {nameof(TemporalIKDriver)} has no model; assign a Pose Model Asset (an " +
                    $"imported .onnx file)", this);
                return;
            }
            if (m_Model.Problem.Length > 0)
            {
                Debug.LogError($"{m_Model.name}: {m_Model.Problem}", this);
                return;
            }
            if (m_Body == null && m_Calibration != null) m_Body = m_Calibration.ToBodyCalibration();
            try
            {
                m_Pipeline = new LivePosePipeline(m_Model.Bytes, m_Model.name, Settings(), m_Body);
            }
            catch (ModelException e)
            {
                Debug.LogError(e.Message, this);
                return;
            }
            catch (ArgumentOutOfRangeException e)
            {
                Debug.LogError($"{name}: a setting is out of range: {e.Message}", this);
                return;
            }
            catch (OnnxRuntimeUnavailableException e)
            {
                UnityPlatform.DisableForMissingNatives(this, e);
                return;
            }
            m_Pipeline.Calibrated += m_OnCalibrated ??= OnCalibrated;
            m_Pipeline.CalibrationFailed += m_OnCalibrationFailed ??= OnCalibrationFailed;
        }

        void Unload()
        {
            m_Pipeline?.Dispose();
            m_Pipeline = null;
            Shown(false);
        }

        void Update()
        {
            if (m_Pipeline == null) return;
            // a destroyed source is none
            ITrackerSampleSource source = m_TrackerSource != null ? m_TrackerSource : null;
            if (source == null) return;
            Shown(m_Pipeline.FollowSource(source, ShownPose(m_Pipeline.Skeleton)));
        }

        void OnCalibrated(BodyCalibration calibration)
        {
            m_Body = calibration;
            Calibrated?.Invoke(calibration);
        }

        void OnCalibrationFailed(string message) => CalibrationFailed?.Invoke(message);
    }
}
