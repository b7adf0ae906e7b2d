using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>
    /// Stage 2a: the Head joint onto the headset's calibrated pose. Position: a share of the correction bends the
    /// spine towards it, the rest moves the whole body. Rotation: the neck turns by a share of the correction, the head
    /// takes the rest, so its global rotation ends on the headset's.
    /// </summary>
    internal static class HeadAlignment
    {
        const int k_Head = CanonicalSkeleton.Head, k_Neck = CanonicalSkeleton.Neck;

        public static void Apply(CanonicalPose pose, Vector3 targetPosition, Quaternion targetRotation, float weight, float spineShare, float neckShare)
        {
            if (!(weight > 0)) return;
            var positions = pose.GlobalPositions;
            var goalPosition = Vector3.Lerp(positions[k_Head], targetPosition, weight);

            // Bend the spine: Spine takes half of its aim, Spine1 all of what remains from it, each scaled by the share.
            if (spineShare > 0)
            {
                Bend(pose, CanonicalSkeleton.Spine, goalPosition, 0.5f * spineShare);
                Bend(pose, CanonicalSkeleton.Spine1, goalPosition, spineShare);
            }

            var head = pose.GlobalRotations[k_Head];
            var goalRotation = QuaternionMath.Slerp(head, targetRotation, weight);
            if (neckShare > 0)
            {
                var correction = goalRotation * Quaternion.Conjugate(head);
                PoseEdit.Rotate(pose, k_Neck, QuaternionMath.Slerp(Quaternion.Identity, correction, neckShare));
            }
            PoseEdit.SetGlobalRotation(pose, k_Head, goalRotation);

            PoseEdit.Translate(pose, goalPosition - positions[k_Head]);
        }

        static void Bend(CanonicalPose pose, int joint, Vector3 goal, float share)
        {
            var pivot = pose.GlobalPositions[joint];
            var aim = QuaternionMath.FromTo(pose.GlobalPositions[k_Head] - pivot, goal - pivot);
            PoseEdit.Rotate(pose, joint, QuaternionMath.Slerp(Quaternion.Identity, aim, share));
        }
    }
}
