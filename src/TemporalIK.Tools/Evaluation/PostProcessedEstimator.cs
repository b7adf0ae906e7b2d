using System;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// Another estimator's pose through a <see cref="PoseProcessor"/>: one row per post-processing configuration, all
    /// sharing one network run. It does not step its source: list it after the source, which
    /// <see cref="EvaluationRunner"/> steps first in every tick (estimators are stepped tick by tick in list
    /// order).
    /// </summary>
    public sealed class PostProcessedEstimator : IPoseEstimator, IScoringSkeletonAware, IFootContactEstimator
    {
        readonly IPoseEstimator m_Source;
        readonly Func<BodyCalibration> m_Calibration;
        CanonicalPose m_Pose;
        Skeleton m_Scoring;
        bool m_First = true;
        double m_LastTime;

        /// <param name="name">Row name, e.g. "model+pin".</param>
        /// <param name="source">The estimator whose pose is processed (stepped by the runner before this one).</param>
        /// <param name="settings">The chain's stages and parameters.</param>
        /// <param name="calibration">
        /// The calibration whose offsets turn device poses into joint poses (null: devices are joints).
        /// </param>
        public PostProcessedEstimator(string name, IPoseEstimator source, PoseProcessorSettings settings,
            Func<BodyCalibration> calibration = null)
        {
            Name = name;
            m_Source = source ?? throw new ArgumentNullException(nameof(source));
            m_Calibration = calibration;
            Processor = new PoseProcessor(settings);
        }

        /// <inheritdoc/>
        public string Name { get; }

        /// <summary>The post-processing chain.</summary>
        public PoseProcessor Processor { get; }

        /// <summary>The body size is the source's; setting it here changes nothing.</summary>
        public float BodySize { set { } }

        /// <summary>The processed pose (the source's until the first <see cref="Step"/>).</summary>
        public CanonicalPose Pose => m_Pose ?? m_Source.Pose;

        /// <summary>
        /// With the grounding stage on: its foot locks (1 while a foot is in contact, heel and toe alike). Otherwise
        /// the source's contacts (none if it reports none).
        /// </summary>
        public FootContacts Contacts
        {
            get
            {
                var s = Processor.Settings;
                if (!s.Grounding || Processor.LegsLeftToApp) return SourceContacts;
                float left = Processor.LeftFoot.InContact ? 1 : 0, right = Processor.RightFoot.InContact ? 1 : 0;
                return new FootContacts
                {
                    LeftHeel = left, LeftToe = left, RightHeel = right, RightToe = right, Known = true,
                };
            }
        }

        FootContacts SourceContacts => m_Source is IFootContactEstimator c ? c.Contacts : default;

        /// <inheritdoc/>
        public void SetScoringSkeleton(Skeleton skeleton) => m_Scoring = skeleton;

        /// <summary>Resets the chain's filters and contacts.</summary>
        public void Reset()
        {
            Processor.Reset();
            m_First = true;
        }

        /// <summary>Processes the pose the source has just made for <paramref name="frame"/>.</summary>
        public void Step(in TrackerFrame frame)
        {
            var source = m_Source.Pose;
            var skeleton = m_Scoring ?? source.Skeleton;
            if (m_Pose == null) m_Pose = new CanonicalPose(skeleton);
            else if (!ReferenceEquals(m_Pose.Skeleton, skeleton)) m_Pose.Skeleton = skeleton;
            m_Pose.RootPosition = source.RootPosition;
            Array.Copy(source.LocalRotations, m_Pose.LocalRotations, CanonicalSkeleton.JointCount);
            m_Pose.ComputeGlobals();

            var joints = frame;
            var calibration = m_Calibration?.Invoke();
            if (calibration != null) calibration.Apply(frame, out joints);
            float dt = m_First ? 0 : (float)(frame.Time - m_LastTime);
            Processor.Process(m_Pose, joints, dt, SourceContacts);
            m_LastTime = frame.Time;
            m_First = false;
        }

        /// <summary>Holds nothing to release (the source is its owner's to dispose).</summary>
        public void Dispose() { }
    }
}
