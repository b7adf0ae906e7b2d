using System;
using System.Collections.Generic;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Inference;
using TemporalIK.Inference.Batching;
using UnityEngine;
using UnityEngine.Serialization;

namespace TemporalIK.Unity
{
    /// <summary>
    /// Drives many avatars (<see cref="CrowdAvatar"/>s: remote players, replayed recordings) through one
    /// <see cref="BatchPosePredictor"/>: every model tick is one ONNX Runtime call for all of them. Each avatar keeps
    /// its own recurrent state, calibration, body size, network buffer and smoothing; avatars come and go as their
    /// components are enabled and disabled, without disturbing the others.
    /// </summary>
    /// <remarks>
    /// Every frame: each avatar's new samples go into its buffer, stamped with their arrival in unscaled time; the
    /// ticks that are due run, batched; each avatar's pose is interpolated for the frame. A new avatar shows the rest
    /// pose under its head for its first ticks and fades into the prediction (its state starts from zero). A frame
    /// allocates nothing; loading the model, and an avatar joining with a body size not seen before, do.
    /// </remarks>
    [AddComponentMenu("Temporal IK/Crowd Driver")]
    [HelpURL(HelpUrls.Root + "multiplayer.md#crowddriver")]
    [DisallowMultipleComponent]
    public sealed class CrowdDriver : MonoBehaviour
    {
        [SerializeField, Tooltip("The pose model (.onnx imported as a Pose Model Asset). For crowds, " +
            "Runtime/Models/temporalik-fast.onnx costs half the default per avatar.")]
        PoseModelAsset m_Model;

        [SerializeField, Tooltip("Most avatars at once; the buffers of every slot are made when the model loads.")]
        int m_Capacity = 32;

        [SerializeField, Tooltip("Hide each new avatar's first ticks (rest pose under the head, then a fade) while " +
            "its state fills from zero.")]
        bool m_HideWarmUp = true;

        [SerializeField, Tooltip("Smooth every avatar's pose with a One Euro filter.")]
        bool m_Smoothing = true;

        [SerializeField, FormerlySerializedAs("m_SmoothingCutoff")]
        [Tooltip("Smoothing cut-off when still (the One Euro filter's minimum cut-off), Hz: lower is smoother and " +
            "lags more.")]
        float m_SmoothingMinCutoff = 1.5f;

        [SerializeField, Tooltip("How fast the cut-off rises with joint speed: higher lags less in fast motion.")]
        float m_SmoothingBeta = 0.5f;

        [SerializeField, Tooltip("Pin every avatar's head and hands to its devices and ground its feet " +
            "(post-processing; its own smoothing replaces the One Euro filter above).")]
        bool m_PostProcessing;

        [SerializeField, Tooltip("Lock each avatar's feet where they were planted while in contact (the model's " +
            "contact outputs decide when it has them, else the feet's height and speed), and keep them above the " +
            "floor; without post-processing above, this grounding runs alone.")]
        bool m_FootLocking = true;

        readonly List<CrowdAvatar> m_Members = new List<CrowdAvatar>();
        BatchPosePredictor m_Predictor;

        /// <summary>The pose model. Setting it reloads the predictor (allocates); every avatar starts afresh.</summary>
        public PoseModelAsset Model
        {
            get => m_Model;
            set
            {
                m_Model = value;
                if (isActiveAndEnabled) Load();
            }
        }

        /// <summary>Most avatars at once (1 to 4096). Setting it reloads the predictor.</summary>
        public int Capacity
        {
            get => m_Capacity;
            set
            {
                if (value < 1 || value > 4096)
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        "the capacity must be between 1 and 4096 avatars");
                m_Capacity = value;
                if (isActiveAndEnabled) Load();
            }
        }

        /// <summary>Whether new avatars hide their first ticks (applies to avatars that join from now on).</summary>
        public bool HideWarmUp
        {
            get => m_HideWarmUp;
            set
            {
                m_HideWarmUp = value;
                if (m_Predictor != null) m_Predictor.Defaults = Settings();
            }
        }

        /// <summary>Whether poses are smoothed (applies to avatars that join from now on).</summary>
        public bool Smoothing
        {
            get => m_Smoothing;
            set
            {
                m_Smoothing = value;
                if (m_Predictor != null) m_Predictor.Defaults = Settings();
            }
        }

        /// <summary>
        /// Whether poses are post-processed: head and hands pinned, feet grounded (applies to avatars that join from
        /// now on).
        /// </summary>
        public bool PostProcessing
        {
            get => m_PostProcessing;
            set
            {
                m_PostProcessing = value;
                if (m_Predictor != null) m_Predictor.Defaults = Settings();
            }
        }

        /// <summary>
        /// Whether every avatar's feet are locked while in contact and kept above the floor, with or without
        /// <see cref="PostProcessing"/> (applies to avatars that join from now on).
        /// </summary>
        public bool FootLocking
        {
            get => m_FootLocking;
            set
            {
                m_FootLocking = value;
                if (m_Predictor != null) m_Predictor.Defaults = Settings();
            }
        }

        /// <summary>The batched predictor, once the model is loaded: counts, batch rows, ticks.</summary>
        public BatchPosePredictor Predictor => m_Predictor;

        /// <summary>
        /// Avatars registered with the driver (enabled <see cref="CrowdAvatar"/>s), with or without a slot.
        /// </summary>
        public int MemberCount => m_Members.Count;

        void OnValidate()
        {
            m_Capacity = Math.Max(1, Math.Min(4096, m_Capacity));
            m_SmoothingMinCutoff = Mathf.Max(0.01f, m_SmoothingMinCutoff);
            m_SmoothingBeta = Mathf.Max(0f, m_SmoothingBeta);
        }

        void OnEnable() => Load();

        void OnDisable() => Unload();

        /// <summary>Adds an avatar (called by <see cref="CrowdAvatar"/> when it is enabled).</summary>
        internal void Add(CrowdAvatar avatar)
        {
            if (m_Members.Contains(avatar)) return;
            m_Members.Add(avatar);
            if (m_Predictor != null) Seat(avatar);
        }

        /// <summary>
        /// Removes an avatar (called by <see cref="CrowdAvatar"/> when it is disabled); the others are not touched.
        /// </summary>
        internal void Remove(CrowdAvatar avatar)
        {
            if (!m_Members.Remove(avatar)) return;
            if (avatar.Slot != null && m_Predictor != null) m_Predictor.Leave(avatar.Slot);
            avatar.Unseat();
        }

        void Load()
        {
            Unload();
            if (m_Model == null)
            {
                Debug.LogWarning($"{name}: {nameof(CrowdDriver)} has no model; assign a Pose Model Asset (an " +
                    $"imported .onnx file)", this);
                return;
            }
            if (m_Model.Problem.Length > 0)
            {
                Debug.LogError($"{m_Model.name}: {m_Model.Problem}", this);
                return;
            }
            try
            {
                m_Predictor = new BatchPosePredictor(m_Model.Bytes, m_Model.name, m_Capacity, Settings());
            }
            catch (ModelException e)
            {
                Debug.LogError(e.Message, this);
                return;
            }
            catch (OnnxRuntimeUnavailableException e)
            {
                UnityPlatform.DisableForMissingNatives(this, e);
                return;
            }
            for (int i = 0; i < m_Members.Count; i++) Seat(m_Members[i]);
        }

        void Unload()
        {
            for (int i = 0; i < m_Members.Count; i++) m_Members[i].Unseat();
            m_Predictor?.Dispose();
            m_Predictor = null;
        }

        void Seat(CrowdAvatar avatar)
        {
            if (!m_Predictor.TryJoin(out var slot, avatar.BodyCalibration()))
            {
                Debug.LogWarning($"{avatar.name}: the crowd is full ({m_Capacity} avatars); raise the " +
                    $"{nameof(CrowdDriver)}'s capacity", avatar);
                return;
            }
            avatar.Seat(slot);
        }

        AvatarSettings Settings()
        {
            var settings = AvatarSettings.Default;
            if (!m_HideWarmUp)
            {
                settings.WarmUpHoldTicks = 0;
                settings.WarmUpFadeTicks = 0;
            }
            settings.Smoothing = m_Smoothing;
            settings.SmoothingMinCutoff = m_SmoothingMinCutoff;
            settings.SmoothingBeta = m_SmoothingBeta;
            // Foot locking without the rest of the post-processing: the grounding stage alone (the One Euro filter
            // above still smooths).
            var post = PoseProcessorSettings.Default;
            if (!m_PostProcessing)
            {
                post = PoseProcessorSettings.None;
                post.Grounding = m_FootLocking;
            }
            post.FootLocking = m_FootLocking;
            settings.PostProcessing = post.AnyStage;
            settings.PostProcessingSettings = post;
            return settings;
        }

        void Update()
        {
            if (m_Predictor == null) return;
            double now = Time.unscaledTimeAsDouble;
            for (int i = 0; i < m_Members.Count; i++) m_Members[i].TakeSamples(now);
            m_Predictor.Advance(now);
            for (int i = 0; i < m_Members.Count; i++) m_Members[i].Publish(now);
        }
    }
}
