using System;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// Stage 3: feet on the floor. A foot touches down when its ankle is near its standing height and slow over the
    /// floor; its ankle is then locked where it touched (on the floor) by two-bone IK on the leg (the network's knee as
    /// the pole, the foot's global rotation kept) until the network lifts it, speeds it up or drifts away; the release
    /// blends back to the network's foot. Ankles never go below their standing height and toes never below the floor.
    /// </summary>
    internal sealed class FootGrounding
    {
        const int k_Joints = CanonicalSkeleton.JointCount;

        readonly FootContact[] m_Feet = new FootContact[2];
        readonly Vector3[] m_RestPositions = new Vector3[k_Joints];
        readonly Quaternion[] m_RestRotations = new Quaternion[k_Joints];
        readonly float[] m_AnkleHeight = new float[2];
        readonly float[] m_ToeHeight = new float[2];
        Skeleton m_Skeleton;

        public FootContact Left => m_Feet[0];

        public FootContact Right => m_Feet[1];

        public void Reset()
        {
            m_Feet[0] = default;
            m_Feet[1] = default;
        }

        public void Apply(CanonicalPose pose, in PoseProcessorSettings settings, float deltaTime)
        {
            if (!ReferenceEquals(pose.Skeleton, m_Skeleton)) Bind(pose.Skeleton);
            var hips = pose.GlobalRotations[CanonicalSkeleton.Hips];
            // Knees bend forward, in the hips' frame.
            var hint = Vector3.Transform(Vector3.UnitZ, hips);
            Foot(pose, 0, CanonicalSkeleton.LeftUpLeg, settings, deltaTime, hint);
            Foot(pose, 1, CanonicalSkeleton.RightUpLeg, settings, deltaTime, hint);
        }

        void Foot(CanonicalPose pose, int side, int upLeg, in PoseProcessorSettings s, float dt, Vector3 hint)
        {
            int leg = upLeg + 1, foot = upLeg + 2, toe = upLeg + 3;
            ref var state = ref m_Feet[side];
            var positions = pose.GlobalPositions;
            var ankle = positions[foot];
            float standing = s.FloorHeight + m_AnkleHeight[side];
            float height = ankle.Y - standing;
            float speed = 0;
            if (state.HasPrevious && dt > 0)
            {
                var step = ankle - state.PreviousAnkle;
                speed = MathF.Sqrt(step.X * step.X + step.Z * step.Z) / dt;
            }
            state.PreviousAnkle = ankle;
            state.HasPrevious = true;

            if (state.InContact)
            {
                var drift = ankle - state.Lock;
                bool release = height > s.ContactHeight * s.ReleaseFactor || speed > s.ContactSpeed * s.ReleaseFactor ||
                               drift.X * drift.X + drift.Z * drift.Z > s.MaxLockDistance * s.MaxLockDistance;
                if (release)
                {
                    state.InContact = false;
                    state.ReleaseOffset = state.Lock - ankle;
                    state.ReleaseRemaining = s.ReleaseSeconds;
                }
            }
            else if (height < s.ContactHeight && speed < s.ContactSpeed)
            {
                // Touch down where the foot is shown now (mid-release too), on the floor.
                var shown = ankle + ReleaseBlend(state, s.ReleaseSeconds) * state.ReleaseOffset;
                state.InContact = true;
                state.Lock = new Vector3(shown.X, standing, shown.Z);
                state.ReleaseRemaining = 0;
            }

            Vector3 goal;
            if (state.InContact) goal = state.Lock;
            else if (state.ReleaseRemaining > 0)
            {
                goal = ankle + ReleaseBlend(state, s.ReleaseSeconds) * state.ReleaseOffset;
                state.ReleaseRemaining = Math.Max(0, state.ReleaseRemaining - dt);
            }
            else goal = ankle;
            if (goal.Y < standing) goal.Y = standing;

            if (Vector3.DistanceSquared(goal, ankle) > 1e-12f)
            {
                var footRotation = pose.GlobalRotations[foot];
                TwoBoneIK.Solve(pose, upLeg, leg, foot, goal, hint);
                PoseEdit.SetGlobalRotation(pose, foot, footRotation);
            }

            // Toes above the floor: pitch the foot about the ankle.
            float toeFloor = s.FloorHeight + m_ToeHeight[side];
            var toeOffset = positions[toe] - positions[foot];
            if (positions[toe].Y < toeFloor)
            {
                float length = toeOffset.Length();
                float y = Math.Min(toeFloor - positions[foot].Y, length);
                float horizontal = MathF.Sqrt(toeOffset.X * toeOffset.X + toeOffset.Z * toeOffset.Z);
                if (horizontal > 1e-6f)
                {
                    float scale = MathF.Sqrt(Math.Max(0, length * length - y * y)) / horizontal;
                    var lifted = new Vector3(toeOffset.X * scale, y, toeOffset.Z * scale);
                    PoseEdit.Rotate(pose, foot, QuaternionMath.FromTo(toeOffset, lifted));
                }
            }
        }

        // 1 at the start of a release, easing to 0 at its end (smoothstep).
        static float ReleaseBlend(in FootContact state, float releaseSeconds)
        {
            if (!(state.ReleaseRemaining > 0) || !(releaseSeconds > 0)) return 0;
            float t = Math.Min(1, state.ReleaseRemaining / releaseSeconds);
            return t * t * (3 - 2 * t);
        }

        void Bind(Skeleton skeleton)
        {
            ForwardKinematics.ComputeRest(skeleton, m_RestPositions, m_RestRotations);
            float lowest = float.MaxValue;
            for (int j = 0; j < k_Joints; j++) lowest = Math.Min(lowest, m_RestPositions[j].Y);
            m_AnkleHeight[0] = m_RestPositions[CanonicalSkeleton.LeftFoot].Y - lowest;
            m_AnkleHeight[1] = m_RestPositions[CanonicalSkeleton.RightFoot].Y - lowest;
            m_ToeHeight[0] = m_RestPositions[CanonicalSkeleton.LeftToeBase].Y - lowest;
            m_ToeHeight[1] = m_RestPositions[CanonicalSkeleton.RightToeBase].Y - lowest;
            m_Skeleton = skeleton;
        }
    }
}
