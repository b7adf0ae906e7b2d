using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// The network through <see cref="PosePredictor"/>, stepped tick by tick with carried state, as at run time.
    /// </summary>
    public sealed class ModelEstimator : IPoseEstimator, IProportionsAware, IFootContactEstimator
    {
        readonly PosePredictor m_Predictor;

        /// <summary>Loads the model at <paramref name="modelPath"/>, reported as <paramref name="name"/>.</summary>
        public ModelEstimator(string name, string modelPath)
        {
            Name = name;
            m_Predictor = PosePredictor.Load(modelPath);
        }

        /// <inheritdoc/>
        public string Name { get; }

        /// <summary>The predictor: its metadata, frame rate and calibration.</summary>
        public PosePredictor Predictor => m_Predictor;

        /// <summary>The predictor's body size.</summary>
        public float BodySize { set => m_Predictor.BodySize = value; }

        /// <summary>The predictor's foot contacts of the last tick (none known for a model without them).</summary>
        public FootContacts Contacts => m_Predictor.Contacts;

        /// <inheritdoc/>
        public void SetProportions(BodyProportions proportions) => m_Predictor.Proportions = proportions;

        /// <inheritdoc/>
        public CanonicalPose Pose => m_Predictor.Pose;

        /// <inheritdoc/>
        public void Reset() => m_Predictor.Reset();

        /// <inheritdoc/>
        public void Step(in TrackerFrame frame) => m_Predictor.Step(frame);

        /// <summary>Releases the ONNX Runtime session.</summary>
        public void Dispose() => m_Predictor.Dispose();
    }
}
