using TemporalIK.Core.Features;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// An estimator that takes the wearer's proportions as a calibration gives them (<see cref="EvaluationBody"/>):
    /// <see cref="EvaluationRunner"/> gives it the performer's, from the rest pose, after the body size.
    /// </summary>
    public interface IProportionsAware
    {
        /// <summary>The proportions a calibration tells (0 where it does not know one).</summary>
        void SetProportions(BodyProportions proportions);
    }
}
