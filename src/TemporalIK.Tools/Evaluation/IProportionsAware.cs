namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// An estimator that takes the wearer's arm span, as a T-pose calibration measures it (the hips' height is not
    /// shown by the three devices, so it stays the model's typical one). <see cref="EvaluationRunner"/> gives it the
    /// performer's, from the rest pose, after the body size.
    /// </summary>
    public interface IProportionsAware
    {
        /// <summary>The wrist-to-wrist distance in a T-pose, in head heights.</summary>
        void SetArmSpan(float headHeights);
    }
}
