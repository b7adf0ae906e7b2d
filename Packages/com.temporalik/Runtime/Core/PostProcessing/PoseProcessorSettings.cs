using System;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// Settings of a <see cref="PoseProcessor"/>: which stages run, and their parameters. A plain serializable value
    /// (Unity can show it in an inspector); <see cref="Validate"/> says which field is out of range.
    /// Lengths in metres, speeds in m/s, times in seconds.
    /// </summary>
    [Serializable]
    public struct PoseProcessorSettings
    {
        /// <summary>Stage 1: One Euro smoothing of the network's pose, in the frame that follows the headset.</summary>
        public bool Smoothing;

        /// <summary>Stage 2: head and neck aligned to the headset (the Head joint on its calibrated pose).</summary>
        public bool PinHead;

        /// <summary>
        /// Stage 2: each hand joint on its controller by two-bone IK (elbow towards the network's elbow).
        /// </summary>
        public bool PinHands;

        /// <summary>Stage 3: foot contacts detected and locked, feet kept above the floor, smooth release.</summary>
        public bool Grounding;

        /// <summary>Whole body, or upper body only (seated: no grounding, legs left to the app).</summary>
        public BodyMode BodyMode;

        /// <summary>Blend of the whole chain's result over its input, 0 (off) to 1 (full). Default 1.</summary>
        public float Weight;

        /// <summary>Smoothing: cut-off of the joint rotations when still, Hz (lower: smoother, more lag).</summary>
        public float SmoothingMinCutoff;

        /// <summary>Smoothing: how fast the rotations' cut-off rises with angular speed, Hz per rad/s.</summary>
        public float SmoothingBeta;

        /// <summary>Smoothing: cut-off of the hips position (relative to the headset) when still, Hz.</summary>
        public float RootMinCutoff;

        /// <summary>Smoothing: how fast the hips position's cut-off rises with its speed, Hz per m/s.</summary>
        public float RootBeta;

        /// <summary>
        /// Pinning: how far the head and hands move from the network's pose to the devices, 0 to 1. Default 1.
        /// </summary>
        public float PinWeight;

        /// <summary>
        /// Pinning: share of the head's rotation correction the neck takes (the head takes the rest), 0 to 1.
        /// </summary>
        public float NeckShare;

        /// <summary>
        /// Pinning: share of the head's slow position correction taken by bending the spine (Spine, Spine1) instead of
        /// moving the whole body, 0 to 1 (the fast part is always the spine's). 0 keeps the network's posture.
        /// </summary>
        public float SpineShare;

        /// <summary>
        /// Pinning: cut-off (Hz) of the low-pass filter through which the whole body follows the head's position
        /// correction; the spine bends by the faster rest (the network's frame-to-frame noise), so that noise does not
        /// shake the whole body. Higher: the body follows the headset more directly.
        /// </summary>
        public float BodyFollowCutoff;

        /// <summary>
        /// Pinning: the most the shoulder (clavicle) turns towards a controller near or past the arm's reach, degrees.
        /// </summary>
        public float ShoulderAssistDegrees;

        /// <summary>
        /// Pinning: soft limit of the arm's reach, metres: over this last stretch before the arm is straight, the hand
        /// eases towards full extension (it may fall short by up to 0.37 × this), so the elbow does not snap. 0: exact.
        /// </summary>
        public float ArmSoftness;

        /// <summary>Pinning: seconds over which a device's pin fades out when it loses tracking, and back in.</summary>
        public float TrackingFadeSeconds;

        /// <summary>Grounding: height of the floor, metres (0 in floor-level tracking space).</summary>
        public float FloorHeight;

        /// <summary>
        /// Grounding: a foot can touch down when its ankle is at most this far above its standing height.
        /// </summary>
        public float ContactHeight;

        /// <summary>
        /// Grounding: a foot can touch down when its ankle moves slower than this over the floor, m/s.
        /// </summary>
        public float ContactSpeed;

        /// <summary>
        /// Grounding: a locked foot is released when the network's foot is higher than <see cref="ContactHeight"/> or
        /// faster than <see cref="ContactSpeed"/> times this factor (hysteresis, 1 or more).
        /// </summary>
        public float ReleaseFactor;

        /// <summary>
        /// Grounding: a locked foot is released when the network's foot has drifted this far from it over the floor.
        /// </summary>
        public float MaxLockDistance;

        /// <summary>Grounding: seconds over which a foot that touches down eases into its lock (smoothstep).</summary>
        public float TouchDownSeconds;

        /// <summary>
        /// Grounding: seconds over which a released foot blends from its lock back to the network's foot.
        /// </summary>
        public float ReleaseSeconds;

        /// <summary>
        /// Grounding: feet are locked while in contact (default). Off: the stage only keeps feet above the floor.
        /// </summary>
        public bool FootLocking;

        /// <summary>
        /// Grounding, with a model that outputs foot contacts: a heel or toe touches down when its probability rises
        /// above this (0 to 1), instead of by <see cref="ContactHeight"/> and <see cref="ContactSpeed"/>.
        /// </summary>
        public float ContactProbability;

        /// <summary>
        /// Grounding, with a model's contacts: a planted heel or toe lifts when its probability falls below this
        /// (hysteresis, at most <see cref="ContactProbability"/>).
        /// </summary>
        public float ReleaseProbability;

        /// <summary>
        /// Grounding, with a model's contacts: how far the whole body may lower (eased) so that a leg reaches its
        /// locked foot, metres; a lock that needs more breaks and releases.
        /// </summary>
        public float MaxHipDrop;

        /// <summary>
        /// With a model's contacts: the time constant (seconds) with which a held lock follows the network's foot over
        /// the floor, so the lock settles on the network's estimate of where the foot stands rather than on where it
        /// touched down (0: the lock stays where contact began).
        /// </summary>
        public float LockFollowSeconds;

        /// <summary>
        /// With a model's contacts: a held foot that the leg cannot reach (even with the body lowered by
        /// <see cref="MaxHipDrop"/>) slides towards the network's foot only as far as the leg needs, and stays
        /// planted; false: the lock breaks and releases.
        /// </summary>
        public bool SlideOutOfReach;

        /// <summary>
        /// The defaults: every stage on, whole body, parameters measured on the validation mocap (post-processing.md).
        /// </summary>
        public static PoseProcessorSettings Default => new PoseProcessorSettings
        {
            Smoothing = true,
            PinHead = true,
            PinHands = true,
            Grounding = true,
            BodyMode = BodyMode.FullBody,
            Weight = 1f,
            SmoothingMinCutoff = 1.5f,
            SmoothingBeta = 0.5f,
            RootMinCutoff = 1.5f,
            RootBeta = 2f,
            PinWeight = 1f,
            NeckShare = 0.4f,
            SpineShare = 0f,
            BodyFollowCutoff = 3f,
            ShoulderAssistDegrees = 20f,
            ArmSoftness = 0.01f,
            TrackingFadeSeconds = 0.25f,
            FloorHeight = 0f,
            ContactHeight = 0.07f,
            ContactSpeed = 1f,
            ReleaseFactor = 3f,
            MaxLockDistance = 0.25f,
            TouchDownSeconds = 0.06f,
            ReleaseSeconds = 0.2f,
            FootLocking = true,
            ContactProbability = 0.6f,
            ReleaseProbability = 0.4f,
            MaxHipDrop = 0f,
            LockFollowSeconds = 3f,
            SlideOutOfReach = true,
        };

        /// <summary>The defaults with every stage off (the chain passes poses through).</summary>
        public static PoseProcessorSettings None
        {
            get
            {
                var s = Default;
                s.Smoothing = s.PinHead = s.PinHands = s.Grounding = false;
                return s;
            }
        }

        /// <summary>Whether any stage is on.</summary>
        public bool AnyStage => Smoothing || PinHead || PinHands || (Grounding && BodyMode == BodyMode.FullBody);

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first field out of range.</summary>
        public void Validate()
        {
            Fraction(Weight, nameof(Weight));
            Positive(SmoothingMinCutoff, nameof(SmoothingMinCutoff));
            NotNegative(SmoothingBeta, nameof(SmoothingBeta));
            Positive(RootMinCutoff, nameof(RootMinCutoff));
            NotNegative(RootBeta, nameof(RootBeta));
            Fraction(PinWeight, nameof(PinWeight));
            Fraction(NeckShare, nameof(NeckShare));
            Fraction(SpineShare, nameof(SpineShare));
            Positive(BodyFollowCutoff, nameof(BodyFollowCutoff));
            if (!(ShoulderAssistDegrees >= 0 && ShoulderAssistDegrees <= 90))
                throw new ArgumentOutOfRangeException(nameof(ShoulderAssistDegrees), ShoulderAssistDegrees,
                    "must be between 0 and 90 degrees");
            NotNegative(ArmSoftness, nameof(ArmSoftness));
            NotNegative(TrackingFadeSeconds, nameof(TrackingFadeSeconds));
            if (!float.IsFinite(FloorHeight))
                throw new ArgumentOutOfRangeException(nameof(FloorHeight), FloorHeight, "must be finite");
            Positive(ContactHeight, nameof(ContactHeight));
            Positive(ContactSpeed, nameof(ContactSpeed));
            if (!(ReleaseFactor >= 1) || float.IsInfinity(ReleaseFactor))
                throw new ArgumentOutOfRangeException(nameof(ReleaseFactor), ReleaseFactor,
                    "must be 1 or more (release above the touch-down thresholds)");
            Positive(MaxLockDistance, nameof(MaxLockDistance));
            NotNegative(TouchDownSeconds, nameof(TouchDownSeconds));
            NotNegative(ReleaseSeconds, nameof(ReleaseSeconds));
            if (!(ContactProbability > 0 && ContactProbability < 1))
                throw new ArgumentOutOfRangeException(nameof(ContactProbability), ContactProbability,
                    "must be between 0 and 1 (exclusive)");
            if (!(ReleaseProbability >= 0 && ReleaseProbability <= ContactProbability))
                throw new ArgumentOutOfRangeException(nameof(ReleaseProbability), ReleaseProbability,
                    $"must be between 0 and ContactProbability ({ContactProbability})");
            NotNegative(MaxHipDrop, nameof(MaxHipDrop));
            NotNegative(LockFollowSeconds, nameof(LockFollowSeconds));
            if (BodyMode != BodyMode.FullBody && BodyMode != BodyMode.UpperBody)
                throw new ArgumentOutOfRangeException(nameof(BodyMode), BodyMode, "must be FullBody or UpperBody");
        }

        static void Fraction(float value, string name)
        {
            if (!(value >= 0 && value <= 1))
                throw new ArgumentOutOfRangeException(name, value, "must be between 0 and 1");
        }

        static void Positive(float value, string name)
        {
            if (!(value > 0) || float.IsInfinity(value))
                throw new ArgumentOutOfRangeException(name, value, "must be positive and finite");
        }

        static void NotNegative(float value, string name)
        {
            if (!(value >= 0) || float.IsInfinity(value))
                throw new ArgumentOutOfRangeException(name, value, "must be finite and not negative");
        }
    }
}
