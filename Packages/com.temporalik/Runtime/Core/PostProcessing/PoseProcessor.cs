using System;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// The chain that turns the network's pose into the one shown: (1) One Euro smoothing in the headset's frame,
    /// (2) the head onto the headset and the hands onto the controllers (two-bone IK, the network's elbows as poles),
    /// (3) feet locked while in contact, kept above the floor, released smoothly. Each stage has a switch in
    /// <see cref="Settings"/>, and <see cref="PoseProcessorSettings.Weight"/> blends the result over the input.
    /// </summary>
    /// <remarks>
    /// Call <see cref="Process(CanonicalPose, in TrackerFrame, float)"/> (or its overload with the model's foot
    /// contacts) once per shown pose, in time order, with the joint poses the devices give (after the
    /// calibration's offsets: <c>calibration.Apply(devices, out joints)</c>), on the skeleton the pose will be shown on
    /// (an avatar's proportions make the pins exact there). A device that is not tracked, or not finite, fades out of
    /// the pinning over <see cref="PoseProcessorSettings.TrackingFadeSeconds"/> and its last good pose is used
    /// meanwhile. Allocates nothing per pose; one instance per pose stream (it holds filter and contact state).
    /// </remarks>
    public sealed class PoseProcessor
    {
        const int k_Joints = CanonicalSkeleton.JointCount;

        readonly PoseSmoothing m_Smoothing = new PoseSmoothing();
        readonly FootGrounding m_Grounding = new FootGrounding();
        readonly HeadAlignment m_Head = new HeadAlignment();
        readonly Quaternion[] m_InputRotations = new Quaternion[k_Joints];
        readonly Vector3[] m_TargetPositions = new Vector3[3];
        readonly Quaternion[] m_TargetRotations = new Quaternion[3];
        readonly bool[] m_HasTarget = new bool[3];
        readonly float[] m_PinWeights = new float[3];
        readonly bool[] m_Reached = new bool[3];
        PoseProcessorSettings m_Settings;

        /// <summary>A chain with <see cref="PoseProcessorSettings.Default"/> settings.</summary>
        public PoseProcessor() : this(PoseProcessorSettings.Default)
        {
        }

        /// <summary>A chain with the given settings.</summary>
        /// <exception cref="ArgumentOutOfRangeException">A setting is out of range (the message names it).</exception>
        public PoseProcessor(PoseProcessorSettings settings)
        {
            Settings = settings;
            Reset();
        }

        /// <summary>
        /// The stages and their parameters. Setting validates them, and keeps the state of the motion so far.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">A setting is out of range (the message names it).</exception>
        public PoseProcessorSettings Settings
        {
            get => m_Settings;
            set
            {
                value.Validate();
                m_Settings = value;
                var filter = m_Smoothing.Filter;
                filter.MinCutoff = value.SmoothingMinCutoff;
                filter.Beta = value.SmoothingBeta;
                filter.SetRoot(value.RootMinCutoff, value.RootBeta);
            }
        }

        /// <summary>
        /// The smoothing filter, for per-joint settings (<see cref="OneEuroPoseFilter.SetJoint"/>; joint 0's rotation
        /// is the hips' relative to the headset's heading, the root position the hips' relative to the head). Setting
        /// <see cref="Settings"/> again resets them to the global values.
        /// </summary>
        public OneEuroPoseFilter SmoothingFilter => m_Smoothing.Filter;

        /// <summary>
        /// Whether the legs are the app's (<see cref="BodyMode.UpperBody"/>): not grounded; the app poses them (and may
        /// seat the hips).
        /// </summary>
        public bool LegsLeftToApp => m_Settings.BodyMode == BodyMode.UpperBody;

        /// <summary>Contact state of the left foot after the last pose.</summary>
        public FootContact LeftFoot => m_Grounding.Left;

        /// <summary>Contact state of the right foot after the last pose.</summary>
        public FootContact RightFoot => m_Grounding.Right;

        /// <summary>
        /// How far the last pose was lowered (metres, at most <see cref="PoseProcessorSettings.MaxHipDrop"/>) so that
        /// the legs reach feet locked by a model's contacts; the head is that much below the headset meanwhile.
        /// </summary>
        public float HipDrop => m_Grounding.HipDrop;

        /// <summary>
        /// Whether the last pose put the device's joint on it (false when its pin was off, fading, or out of reach).
        /// </summary>
        public bool Reached(TrackerDevice device) => m_Reached[(int)device];

        /// <summary>The current pin weight of a device (1 tracked, 0 lost, in between while fading).</summary>
        public float PinWeight(TrackerDevice device) => m_PinWeights[(int)device];

        /// <summary>
        /// Forgets the motion so far (filter, contacts, device fades), e.g. after a teleport or a restart.
        /// </summary>
        public void Reset()
        {
            m_Smoothing.Reset();
            m_Grounding.Reset();
            m_Head.Reset();
            for (int d = 0; d < 3; d++)
            {
                m_HasTarget[d] = false;
                m_PinWeights[d] = 0;
                m_Reached[d] = false;
            }
        }

        /// <summary>
        /// Runs the chain on one pose, in place, <paramref name="deltaTime"/> seconds after the previous one (0 or less
        /// on the first after <see cref="Reset"/>: the filter passes it through and the pins of tracked devices start
        /// at full weight; a device seen later fades in).
        /// </summary>
        /// <param name="pose">The network's pose (globals current); on return the processed pose, globals
        /// current.</param>
        /// <param name="joints">Head, LeftHand and RightHand joint poses from the devices (calibration applied),
        /// runtime space.</param>
        /// <param name="deltaTime">Seconds since the previous call.</param>
        public void Process(CanonicalPose pose, in TrackerFrame joints, float deltaTime) =>
            Process(pose, joints, deltaTime, default);

        /// <summary>
        /// <see cref="Process(CanonicalPose, in TrackerFrame, float)"/> with the network's foot contact probabilities
        /// for this pose: when <see cref="FootContacts.Known"/>, they decide when the grounding stage locks a foot
        /// (<see cref="PoseProcessorSettings.ContactProbability"/>) instead of the foot's height and speed.
        /// </summary>
        /// <param name="pose">The network's pose (globals current); on return the processed pose.</param>
        /// <param name="joints">
        /// Head, LeftHand and RightHand joint poses from the devices (calibration applied).
        /// </param>
        /// <param name="deltaTime">Seconds since the previous call.</param>
        /// <param name="contacts">The model's contacts for this pose (default: none known).</param>
        public void Process(CanonicalPose pose, in TrackerFrame joints, float deltaTime, in FootContacts contacts)
        {
            if (pose == null) throw new ArgumentNullException(nameof(pose));
            var s = m_Settings;
            bool first = !(deltaTime > 0);
            UpdateTargets(joints, deltaTime, first);
            for (int d = 0; d < 3; d++) m_Reached[d] = false;
            if (!s.AnyStage) return;
            float weight = s.Weight;
            if (!(weight > 0)) return;

            var local = pose.LocalRotations;
            var inputRoot = pose.RootPosition;
            Array.Copy(local, m_InputRotations, k_Joints);
            bool upperBody = s.BodyMode == BodyMode.UpperBody;

            if (s.Smoothing && m_HasTarget[0])
                m_Smoothing.Apply(pose, m_TargetPositions[0], m_TargetRotations[0], deltaTime);

            if (s.PinHead && m_HasTarget[0])
            {
                float w = s.PinWeight * m_PinWeights[0];
                m_Head.Apply(pose, m_TargetPositions[0], m_TargetRotations[0], w, upperBody ? 1f : s.SpineShare,
                    s.NeckShare, s.BodyFollowCutoff, deltaTime);
                m_Reached[0] = w >= 1;
            }
            if (s.PinHands)
            {
                for (int d = 1; d < 3; d++)
                {
                    if (!m_HasTarget[d]) continue;
                    float w = s.PinWeight * m_PinWeights[d];
                    int arm = d == 1 ? CanonicalSkeleton.LeftArm : CanonicalSkeleton.RightArm;
                    m_Reached[d] = HandPinning.Apply(pose, arm, m_TargetPositions[d], m_TargetRotations[d], w,
                        s.ShoulderAssistDegrees, s.ArmSoftness) && w >= 1;
                }
            }
            // Upper body only: the legs are the app's, left as they came, hanging from wherever the hips went.
            if (s.Grounding && !upperBody)
            {
                m_Grounding.Apply(pose, s, first ? 0 : deltaTime, contacts);
                if (m_Grounding.HipDrop > 0) Repin(pose, s);
            }

            if (weight < 1)
            {
                pose.RootPosition = Vector3.Lerp(inputRoot, pose.RootPosition, weight);
                for (int j = 0; j < k_Joints; j++)
                    local[j] = QuaternionMath.Slerp(m_InputRotations[j], local[j], weight);
                pose.ComputeGlobals();
                for (int d = 0; d < 3; d++) m_Reached[d] = false;
            }

            if (!PoseEdit.IsFinite(pose))
            {
                // Never pass a NaN on: show the input, start the stages over.
                pose.RootPosition = inputRoot;
                Array.Copy(m_InputRotations, local, k_Joints);
                pose.ComputeGlobals();
                Reset();
            }
        }

        // After the grounding lowered the body: the hands back onto their controllers (the shoulders already turned);
        // the head stays lowered.
        void Repin(CanonicalPose pose, in PoseProcessorSettings s)
        {
            m_Reached[0] = false;
            if (!s.PinHands) return;
            for (int d = 1; d < 3; d++)
            {
                if (!m_HasTarget[d]) continue;
                float w = s.PinWeight * m_PinWeights[d];
                int arm = d == 1 ? CanonicalSkeleton.LeftArm : CanonicalSkeleton.RightArm;
                m_Reached[d] = HandPinning.Apply(pose, arm, m_TargetPositions[d], m_TargetRotations[d], w,
                    0, s.ArmSoftness) && w >= 1;
            }
        }

        void UpdateTargets(in TrackerFrame joints, float deltaTime, bool first)
        {
            float fade = m_Settings.TrackingFadeSeconds;
            for (int d = 0; d < 3; d++)
            {
                var device = joints[(TrackerDevice)d];
                bool good = device.IsTracked && PoseEdit.IsFinite(device.Position)
                    && PoseEdit.IsFinite(device.Rotation) &&
                            device.Rotation.LengthSquared() > 1e-6f;
                if (good)
                {
                    m_TargetPositions[d] = device.Position;
                    m_TargetRotations[d] = Quaternion.Normalize(device.Rotation);
                    m_HasTarget[d] = true;
                }
                float goal = good ? 1 : 0;
                if (first || !(fade > 0)) m_PinWeights[d] = m_HasTarget[d] ? goal : 0;
                else
                {
                    float step = deltaTime / fade;
                    m_PinWeights[d] = goal > m_PinWeights[d] ? Math.Min(goal, m_PinWeights[d] + step)
                        : Math.Max(goal, m_PinWeights[d] - step);
                }
            }
        }
    }
}
