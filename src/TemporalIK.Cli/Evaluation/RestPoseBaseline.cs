using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Cli.Evaluation
{
    /// <summary>
    /// Baseline: the reference skeleton's rest pose (given at body size 1), scaled to the wearer, turned to the head's heading and
    /// hung under the head so its Head joint sits on the tracked head.
    /// </summary>
    public sealed class RestPoseBaseline : IPoseEstimator
    {
        readonly Skeleton m_Reference;
        readonly float m_ReferenceBodySize;
        CanonicalPose m_Pose;
        Vector3 m_RestHeadFromHips;
        float m_Yaw;

        public RestPoseBaseline(Skeleton reference, float referenceBodySize)
        {
            m_Reference = reference;
            m_ReferenceBodySize = referenceBodySize;
            BodySize = referenceBodySize;
        }

        public string Name => "rest pose";

        public float BodySize
        {
            set
            {
                var skeleton = ReferenceSkeleton.Scale(m_Reference, value);
                m_Pose = new CanonicalPose(skeleton);
                var positions = new Vector3[skeleton.JointCount];
                var rotations = new Quaternion[skeleton.JointCount];
                ForwardKinematics.ComputeRest(skeleton, positions, rotations);
                m_RestHeadFromHips = positions[CanonicalSkeleton.Head] - positions[CanonicalSkeleton.Hips];
            }
        }

        public CanonicalPose Pose => m_Pose;

        public void Reset() => m_Yaw = 0;

        public void Step(in TrackerFrame frame)
        {
            var heading = Heading.FromHead(frame.Head.Position, frame.Head.Rotation, m_Yaw);
            m_Yaw = heading.Yaw;
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++) m_Pose.GlobalRotations[j] = heading.Rotation;
            m_Pose.SetFromGlobalRotations(frame.Head.Position - Vector3.Transform(m_RestHeadFromHips, heading.Rotation));
        }

        public void Dispose() { }
    }
}
