using System;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// The network through <see cref="PosePredictor.PredictRecording(TrackerRecording)"/>: each motion predicted
    /// offline as a whole (segments side by side by default), then handed out tick by tick. What <c>temporalik
    /// predict</c> writes, scored like the stepped model.
    /// </summary>
    public sealed class OfflineModelEstimator : IPoseEstimator, IRecordingAware, IProportionsAware
    {
        readonly PosePredictor m_Predictor;
        SkeletalMotion m_Motion;
        CanonicalPose m_Pose;
        int m_Tick;

        /// <summary>Loads the model; <paramref name="segmentation"/> null keeps the predictor's default.</summary>
        public OfflineModelEstimator(string name, string modelPath, SequenceSegmentation? segmentation = null)
        {
            Name = name;
            m_Predictor = PosePredictor.Load(modelPath);
            if (segmentation.HasValue) m_Predictor.Segmentation = segmentation.Value;
            m_Pose = new CanonicalPose(m_Predictor.Skeleton);
        }

        /// <inheritdoc />
        public string Name { get; }

        /// <summary>The predictor (its metadata, segmentation).</summary>
        public PosePredictor Predictor => m_Predictor;

        /// <inheritdoc />
        public float BodySize { set => m_Predictor.BodySize = value; }

        /// <inheritdoc/>
        public void SetProportions(BodyProportions proportions) => m_Predictor.Proportions = proportions;

        /// <inheritdoc />
        public CanonicalPose Pose => m_Pose;

        /// <inheritdoc />
        public void Reset()
        {
            m_Motion = null;
            m_Tick = 0;
        }

        /// <inheritdoc />
        public void SetRecording(TrackerRecording recording)
        {
            m_Motion = m_Predictor.PredictRecording(recording);
            if (!ReferenceEquals(m_Pose.Skeleton, m_Motion.Skeleton)) m_Pose = new CanonicalPose(m_Motion.Skeleton);
            m_Tick = 0;
        }

        /// <inheritdoc />
        public void Step(in TrackerFrame frame)
        {
            if (m_Motion == null)
                throw new InvalidOperationException(
                    $"{Name}: offline prediction needs the recording first (IRecordingAware.SetRecording)");
            m_Pose.SetFromMotion(m_Motion, Math.Min(m_Tick++, m_Motion.FrameCount - 1));
        }

        /// <inheritdoc />
        public void Dispose() => m_Predictor.Dispose();
    }
}
