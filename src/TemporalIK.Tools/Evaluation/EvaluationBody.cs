namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// What an estimator is told of each performer's proportions (<see cref="EvaluationRunner.Body"/>), as a wearer's
    /// calibration would tell the runtime.
    /// </summary>
    public enum EvaluationBody
    {
        /// <summary>What a T-pose measures: the arm span; the hip height unknown.</summary>
        TPose,

        /// <summary>Both proportions, as for a wearer who also states the hip height.</summary>
        Full,

        /// <summary>Neither (no T-pose taken).</summary>
        None,
    }
}
