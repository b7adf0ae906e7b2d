using TemporalIK.Core.Features;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// An estimator that also says, each tick, which feet are planted: a model with contact outputs (its
    /// probabilities), or a post-processing chain (its foot locks). <see cref="EvaluationRunner"/> scores them against
    /// the mocap's contact labels after every <see cref="IPoseEstimator.Step"/>.
    /// </summary>
    public interface IFootContactEstimator
    {
        /// <summary>
        /// The contacts of the last <see cref="IPoseEstimator.Step"/>; <see cref="FootContacts.Known"/> false when
        /// there are none (a model without contact outputs).
        /// </summary>
        FootContacts Contacts { get; }
    }
}
