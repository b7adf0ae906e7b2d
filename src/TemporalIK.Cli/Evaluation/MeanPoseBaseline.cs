using System;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Cli.Evaluation
{
    /// <summary>
    /// Baseline: the training set's mean output vector, decoded every tick in that tick's frame of reference
    /// by the model's own feature configuration, i.e. the mean pose carried under the head.
    /// </summary>
    public sealed class MeanPoseBaseline : IPoseEstimator
    {
        readonly IFeatureSet m_Features;
        readonly float[] m_MeanOutput;
        readonly float[] m_Input;
        readonly Skeleton m_Reference;
        readonly float m_ReferenceBodySize;
        CanonicalPose m_Pose;

        public MeanPoseBaseline(IFeatureSet features, float[] meanOutput, Skeleton reference, float referenceBodySize)
        {
            if (meanOutput.Length != features.OutputSize)
                throw new ArgumentException($"mean output has {meanOutput.Length} values, the '{features.Name}' layout needs {features.OutputSize}");
            m_Features = features;
            m_MeanOutput = meanOutput;
            m_Input = new float[features.InputSize];
            m_Reference = reference;
            m_ReferenceBodySize = referenceBodySize;
            BodySize = referenceBodySize;
        }

        public string Name => "mean pose";

        public float BodySize
        {
            set
            {
                m_Features.BodySize = value;
                m_Pose = new CanonicalPose(ReferenceSkeleton.Scale(m_Reference, value));
            }
        }

        public CanonicalPose Pose => m_Pose;

        public void Reset() => m_Features.Reset();

        public void Step(in TrackerFrame frame)
        {
            m_Features.EncodeInput(frame, m_Input);
            m_Features.DecodeOutput(m_MeanOutput, m_Pose);
        }

        public void Dispose() { }
    }
}
