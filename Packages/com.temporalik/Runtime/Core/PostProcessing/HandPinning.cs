using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// Stage 2b: a hand joint onto its controller's calibrated pose by <see cref="TwoBoneIK"/> on the arm, with the
    /// network's elbow as the pole (a nearly straight arm bends down and back), and the hand's global rotation set to
    /// the controller's.
    /// </summary>
    internal static class HandPinning
    {
        // Elbows hang down and a little back in the chest's frame (+Y up, +Z forward).
        static readonly Vector3 s_ElbowHint = Vector3.Normalize(new Vector3(0, -1, -0.5f));

        /// <returns>Whether the controller was within reach of the arm.</returns>
        public static bool Apply(CanonicalPose pose, int arm, Vector3 targetPosition, Quaternion targetRotation, float weight)
        {
            if (!(weight > 0)) return true;
            int foreArm = arm + 1, hand = arm + 2;
            var handRotation = pose.GlobalRotations[hand];
            var goal = Vector3.Lerp(pose.GlobalPositions[hand], targetPosition, weight);
            var hint = Vector3.Transform(s_ElbowHint, pose.GlobalRotations[CanonicalSkeleton.Spine1]);
            bool reached = TwoBoneIK.Solve(pose, arm, foreArm, hand, goal, hint);
            PoseEdit.SetGlobalRotation(pose, hand, QuaternionMath.Slerp(handRotation, targetRotation, weight));
            return reached;
        }
    }
}
