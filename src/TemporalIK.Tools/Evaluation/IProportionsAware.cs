using TemporalIK.Core.Features;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// An estimator that takes the wearer's proportions as a calibration gives them (<see cref="EvaluationBody"/>):
    /// <see cref="EvaluationRunner"/> gives it the performer's, from the rest pose, after the body size.
    /// </summary>
    public interface IProportionsAware
    {
        /// <summary>
        /// The proportions a calibration tells (0 where it does not know one); with <paramref name="typicalHips"/> the
        /// model's own typical hip height stands in for an unknown one.
        /// </summary>
        void SetProportions(BodyProportions proportions, bool typicalHips = false);
    }
}
