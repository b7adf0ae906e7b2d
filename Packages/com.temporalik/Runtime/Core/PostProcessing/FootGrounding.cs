using System;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// Stage 3: feet on the floor. A foot touches down when its ankle is near its standing height and slow over the
    /// floor; it is then locked where it was shown (settling onto the floor) with the rotation it had, until the
    /// network lifts it, speeds it up or drifts away. The lock's weight eases in at touch-down and out at the release
    /// (smoothstep over <see cref="PoseProcessorSettings.TouchDownSeconds"/> and
    /// <see cref="PoseProcessorSettings.ReleaseSeconds"/>), so the foot's speed never jumps. The leg reaches the shown
    /// ankle by two-bone IK (the network's knee as the pole, a soft limit of reach). Ankles never go more than a
    /// centimetre below their standing height (a soft clamp) and toes never below the floor.
    /// </summary>
    /// <remarks>
    /// With a model's contact probabilities (<see cref="FootContacts.Known"/>) the network decides instead: a heel or
    /// toe touches down when its probability rises above <see cref="PoseProcessorSettings.ContactProbability"/> and
    /// lifts below <see cref="PoseProcessorSettings.ReleaseProbability"/>; the foot is locked while either is down,
    /// its ankle (or, once the heel has lifted, its toe, so the foot rolls over it) kept where contact began and its
    /// yaw kept from then, pitch and roll the network's. A lock the leg cannot reach first lowers the whole body,
    /// eased, by up to <see cref="PoseProcessorSettings.MaxHipDrop"/>; a lock that needs more breaks and is
    /// released.
    /// </remarks>
    internal sealed class FootGrounding
    {
        const int k_Joints = CanonicalSkeleton.JointCount;

        // Soft limit of the legs' reach (metres), so a lock the hips have nearly outrun does not snap the knee.
        const float k_LegSoftness = 0.02f;

        // The floor clamp: an ankle below its standing height is eased to at most this much below it (metres), with no
        // kink in its path (a hard clamp makes a jerk spike at every touch of the floor).
        const float k_FloorSoftness = 0.01f;

        readonly FootContact[] m_Feet = new FootContact[2];
        readonly Vector3[] m_RestPositions = new Vector3[k_Joints];
        readonly Quaternion[] m_RestRotations = new Quaternion[k_Joints];
        readonly float[] m_AnkleHeight = new float[2];
        readonly float[] m_ToeHeight = new float[2];
        readonly Vector3[] m_Goals = new Vector3[2];
        readonly Quaternion[] m_GoalRotations = new Quaternion[2];
        Skeleton m_Skeleton;
        float m_HipDrop;

        public FootContact Left => m_Feet[0];

        public FootContact Right => m_Feet[1];

        // How far the whole body is lowered so the legs reach their locks (model contacts only), metres.
        public float HipDrop => m_HipDrop;

        public void Reset()
        {
            m_Feet[0] = default;
            m_Feet[1] = default;
            m_HipDrop = 0;
        }

        public void Apply(CanonicalPose pose, in PoseProcessorSettings settings, float deltaTime,
            in FootContacts contacts)
        {
            if (!ReferenceEquals(pose.Skeleton, m_Skeleton)) Bind(pose.Skeleton);
            // Knees bend forward, in the hips' frame.
            var hint = Vector3.Transform(Vector3.UnitZ, pose.GlobalRotations[CanonicalSkeleton.Hips]);
            if (contacts.Known)
            {
                ModelFeet(pose, settings, deltaTime, contacts, hint);
                return;
            }
            m_HipDrop = 0;
            Foot(pose, 0, CanonicalSkeleton.LeftUpLeg, settings, deltaTime, hint);
            Foot(pose, 1, CanonicalSkeleton.RightUpLeg, settings, deltaTime, hint);
        }

        void Foot(CanonicalPose pose, int side, int upLeg, in PoseProcessorSettings s, float dt, Vector3 hint)
        {
            int foot = upLeg + 2;
            ref var state = ref m_Feet[side];
            var positions = pose.GlobalPositions;
            var ankle = positions[foot];
            var footRotation = pose.GlobalRotations[foot];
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
                state.InContact = s.FootLocking && !(height > s.ContactHeight * s.ReleaseFactor
                    || speed > s.ContactSpeed * s.ReleaseFactor ||
                                    drift.X * drift.X + drift.Z * drift.Z > s.MaxLockDistance * s.MaxLockDistance);
            }
            else if (s.FootLocking && height < s.ContactHeight && speed < s.ContactSpeed)
            {
                // Touch down where the foot is shown now (it may still be easing out of an earlier lock), turned as
                // shown.
                state.Lock = Vector3.Lerp(ankle, state.Lock, state.Weight);
                state.LockRotation = QuaternionMath.Slerp(footRotation, state.LockRotation, state.Weight);
                state.InContact = true;
            }

            // Ease the lock's weight in or out, and settle the lock onto the floor.
            Ease(ref state, s, dt);
            if (state.InContact && dt > 0)
                state.Lock.Y += LowPass.Alpha(1 / Math.Max(1e-3f, s.ReleaseSeconds), dt)
                    * (Math.Max(standing, Math.Min(state.Lock.Y, ankle.Y)) - state.Lock.Y);

            var goal = ankle;
            var goalRotation = footRotation;
            if (state.Weight > 0)
            {
                goal = Vector3.Lerp(ankle, state.Lock, state.Weight);
                goalRotation = QuaternionMath.Slerp(footRotation, state.LockRotation, state.Weight);
            }
            Place(pose, side, upLeg, goal, goalRotation, s, hint);
        }

        // The leg onto the ankle goal (soft floor clamp, two-bone IK), the foot turned to its goal, the toe above the
        // floor.
        void Place(CanonicalPose pose, int side, int upLeg, Vector3 goal, Quaternion goalRotation,
            in PoseProcessorSettings s, Vector3 hint)
        {
            int leg = upLeg + 1, foot = upLeg + 2, toe = upLeg + 3;
            var positions = pose.GlobalPositions;
            var ankle = positions[foot];
            float standing = s.FloorHeight + m_AnkleHeight[side];
            float clearance = goal.Y - standing;
            if (clearance < 0) goal.Y = standing - k_FloorSoftness * (1 - MathF.Exp(clearance / k_FloorSoftness));

            if (Vector3.DistanceSquared(goal, ankle) > 1e-12f)
                TwoBoneIK.Solve(pose, upLeg, leg, foot, goal, hint, k_LegSoftness);
            PoseEdit.SetGlobalRotation(pose, foot, goalRotation);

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

        // Model contacts: both feet's goals first, then the body lowered for locks out of the legs' reach, then the
        // legs.
        void ModelFeet(CanonicalPose pose, in PoseProcessorSettings s, float dt, in FootContacts contacts, Vector3 hint)
        {
            float needed = 0;
            for (int side = 0; side < 2; side++)
            {
                int upLeg = side == 0 ? CanonicalSkeleton.LeftUpLeg : CanonicalSkeleton.RightUpLeg;
                ModelGoal(pose, side, upLeg, s, dt, contacts[2 * side], contacts[2 * side + 1]);
                ref var state = ref m_Feet[side];
                float drop = DropToReach(pose, upLeg, m_Goals[side]);
                if (state.InContact && !(drop <= s.MaxHipDrop))
                {
                    if (s.SlideOutOfReach) drop = SlideIntoReach(pose, side, upLeg, s.MaxHipDrop);
                    else
                    {
                        // Out of reach even with the body lowered: release (eased out from the next pose on).
                        state.InContact = false;
                        state.OutOfReach = true;
                    }
                }
                if (state.InContact) needed = Math.Max(needed, drop);
            }
            // Lower as fast as a foot touches down, come back up as fast as one is released.
            float seconds = needed > m_HipDrop ? s.TouchDownSeconds : s.ReleaseSeconds;
            m_HipDrop = seconds > 0 && dt > 0 ? m_HipDrop + (needed - m_HipDrop) * Math.Min(1, dt / seconds) : needed;
            if (m_HipDrop > 0) PoseEdit.Translate(pose, new Vector3(0, -m_HipDrop, 0));
            Place(pose, 0, CanonicalSkeleton.LeftUpLeg, m_Goals[0], m_GoalRotations[0], s, hint);
            Place(pose, 1, CanonicalSkeleton.RightUpLeg, m_Goals[1], m_GoalRotations[1], s, hint);
        }

        // One foot's contact state from its heel and toe probabilities, its lock, and its goal (m_Goals,
        // m_GoalRotations).
        void ModelGoal(CanonicalPose pose, int side, int upLeg, in PoseProcessorSettings s, float dt, float heel,
            float toe)
        {
            int foot = upLeg + 2, toeJoint = upLeg + 3;
            ref var state = ref m_Feet[side];
            var positions = pose.GlobalPositions;
            var ankle = positions[foot];
            var footRotation = pose.GlobalRotations[foot];
            var toeOffset = m_Skeleton.RestOffsets[toeJoint];
            state.PreviousAnkle = ankle;
            state.HasPrevious = true;

            state.HeelDown = state.HeelDown ? heel >= s.ReleaseProbability : heel > s.ContactProbability;
            state.ToeDown = state.ToeDown ? toe >= s.ReleaseProbability : toe > s.ContactProbability;
            bool down = s.FootLocking && (state.HeelDown || state.ToeDown);
            if (!down) state.OutOfReach = false;
            if (state.InContact) state.InContact = down;
            else if (down && !(state.OutOfReach && state.Weight > 0))
            {
                // Touch down where the foot is shown now (it may still be easing out of an earlier lock).
                var held = LockedRotation(state, footRotation);
                var shown = Vector3.Lerp(ankle, LockedAnkle(state, held, toeOffset), state.Weight);
                state.LockRotation = QuaternionMath.Slerp(footRotation, held, state.Weight);
                state.Lock = shown;
                state.HeldSeconds = 0;
                state.OnToe = false;
                state.OutOfReach = false;
                state.InContact = true;
            }
            bool onToe = state.ToeDown && !state.HeelDown;
            if (state.InContact && onToe != state.OnToe)
            {
                // Move the lock between ankle and toe where the foot is held now, so nothing jumps.
                var held = LockedRotation(state, footRotation);
                var lockedAnkle = LockedAnkle(state, held, toeOffset);
                if (onToe) state.ToeLock = lockedAnkle + Vector3.Transform(toeOffset, held);
                else state.Lock = lockedAnkle;
                state.OnToe = onToe;
            }

            Ease(ref state, s, dt);
            if (state.InContact && dt > 0)
            {
                state.HeldSeconds += dt;
                if (s.LockFollowSeconds > 0)
                {
                    // The lock is the running mean of where the network shows the foot since touch-down (its best
                    // estimate of where the foot stands, as the network's own error averages out), then, after
                    // LockFollowSeconds, a slow follow with that time constant: a planted foot barely moves, and
                    // never drifts away from the network's.
                    float follow = dt / (Math.Min(state.HeldSeconds, s.LockFollowSeconds) + dt);
                    var toePosition = positions[toeJoint];
                    state.Lock.X += follow * (ankle.X - state.Lock.X);
                    state.Lock.Z += follow * (ankle.Z - state.Lock.Z);
                    state.ToeLock.X += follow * (toePosition.X - state.ToeLock.X);
                    state.ToeLock.Z += follow * (toePosition.Z - state.ToeLock.Z);
                }
                // Settle the held joint onto the floor, as the height-based locks do.
                float alpha = LowPass.Alpha(1 / Math.Max(1e-3f, s.ReleaseSeconds), dt);
                if (state.OnToe)
                {
                    float floor = s.FloorHeight + m_ToeHeight[side];
                    state.ToeLock.Y += alpha
                        * (Math.Max(floor, Math.Min(state.ToeLock.Y, positions[toeJoint].Y)) - state.ToeLock.Y);
                }
                else
                {
                    float floor = s.FloorHeight + m_AnkleHeight[side];
                    state.Lock.Y += alpha * (Math.Max(floor, Math.Min(state.Lock.Y, ankle.Y)) - state.Lock.Y);
                }
            }

            m_Goals[side] = ankle;
            m_GoalRotations[side] = footRotation;
            if (state.Weight > 0)
            {
                var held = LockedRotation(state, footRotation);
                m_Goals[side] = Vector3.Lerp(ankle, LockedAnkle(state, held, toeOffset), state.Weight);
                m_GoalRotations[side] = QuaternionMath.Slerp(footRotation, held, state.Weight);
            }
        }

        // The network's foot rotation turned about the vertical to the lock's yaw (pitch and roll stay the network's).
        static Quaternion LockedRotation(in FootContact state, Quaternion footRotation) =>
            Quaternion.Normalize(Yaw(state.LockRotation) * Quaternion.Conjugate(Yaw(footRotation)) * footRotation);

        // Where the lock holds the ankle: its own lock, or below the locked toe for the foot's rotation.
        // The lock's weight eases towards 1 while in contact (over TouchDownSeconds) and towards 0 after it (over
        // ReleaseSeconds): a linear ramp under a smoothstep, so the foot's speed never jumps.
        static void Ease(ref FootContact state, in PoseProcessorSettings s, float dt)
        {
            float seconds = state.InContact ? s.TouchDownSeconds : s.ReleaseSeconds;
            float ramp = seconds > 0 && dt > 0 ? dt / seconds : 1;
            state.Ramp = state.InContact ? Math.Min(1, state.Ramp + ramp) : Math.Max(0, state.Ramp - ramp);
            state.Weight = state.Ramp * state.Ramp * (3 - 2 * state.Ramp);
        }

        static Vector3 LockedAnkle(in FootContact state, Quaternion rotation, Vector3 toeOffset) =>
            state.OnToe ? state.ToeLock - Vector3.Transform(toeOffset, rotation) : state.Lock;

        // The twist of a global rotation about the vertical (canonical rest rotations are identity).
        static Quaternion Yaw(Quaternion q)
        {
            var twist = new Quaternion(0, q.Y, 0, q.W);
            float length = twist.Length();
            return length > 1e-6f ? Quaternion.Multiply(twist, 1 / length) : Quaternion.Identity;
        }

        // How far the hips must come down for the leg to reach the goal (0 if it does; infinity if lowering cannot
        // help).
        // Moves a held lock towards the network's foot only as far as the leg (with the body lowered by at most
        // maxDrop) needs to reach it, so the foot stays planted and slides no more than the hips force it to. The
        // network's own ankle is always in reach; bisection finds the nearest reachable point on the way there.
        float SlideIntoReach(CanonicalPose pose, int side, int upLeg, float maxDrop)
        {
            var from = m_Goals[side];
            var to = pose.GlobalPositions[upLeg + 2];
            float low = 0, high = 1;
            for (int i = 0; i < 10; i++)
            {
                float mid = 0.5f * (low + high);
                if (DropToReach(pose, upLeg, Vector3.Lerp(from, to, mid)) <= maxDrop) high = mid;
                else low = mid;
            }
            var goal = Vector3.Lerp(from, to, high);
            ref var state = ref m_Feet[side];
            var shift = (goal - from) / Math.Max(state.Weight, 1e-3f);
            state.Lock += shift;
            state.ToeLock += shift;
            m_Goals[side] = goal;
            return DropToReach(pose, upLeg, goal);
        }

        static float DropToReach(CanonicalPose pose, int upLeg, Vector3 goal)
        {
            var p = pose.GlobalPositions;
            float length = Vector3.Distance(p[upLeg], p[upLeg + 1]) + Vector3.Distance(p[upLeg + 1], p[upLeg + 2]);
            var v = goal - p[upLeg];
            if (v.LengthSquared() <= length * length) return 0;
            float horizontal = v.X * v.X + v.Z * v.Z;
            if (horizontal >= length * length) return float.PositiveInfinity;
            float drop = -v.Y - MathF.Sqrt(length * length - horizontal);
            return drop > 0 ? drop : float.PositiveInfinity;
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
