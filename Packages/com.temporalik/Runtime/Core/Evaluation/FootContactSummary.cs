namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Foot contact figures of an estimator against the mocap's labels (<see cref="FootContactAccumulator"/>). Counted
    /// per foot and frame; a foot is in contact when its heel or toe is. Figures that need the estimator's contacts
    /// are null when it reported none.
    /// </summary>
    public sealed class FootContactSummary
    {
        /// <summary>Frames compared.</summary>
        public long FrameCount { get; set; }

        /// <summary>Frames on which the estimator reported contacts.</summary>
        public long KnownFrameCount { get; set; }

        /// <summary>Share of foot-frames the mocap labels in contact.</summary>
        public double TrueContactFraction { get; set; }

        /// <summary>Share of foot-frames the estimator puts in contact.</summary>
        public double? PredictedContactFraction { get; set; }

        /// <summary>Of the foot-frames the estimator puts in contact, the share the mocap has in contact.</summary>
        public double? Precision { get; set; }

        /// <summary>Of the foot-frames the mocap has in contact, the share the estimator puts in contact.</summary>
        public double? Recall { get; set; }

        /// <summary>The estimator's contacts (runs of contact frames of one foot; its foot locks).</summary>
        public long ContactCount { get; set; }

        /// <summary>Mean duration of the estimator's contacts, seconds.</summary>
        public double? MeanContactSeconds { get; set; }

        /// <summary>
        /// Mean horizontal speed of the predicted foot joints (Foot, ToeBase) on the frames their true joints are
        /// labelled in contact, cm/s.
        /// </summary>
        public double SkatingCmPerS { get; set; }

        /// <summary>The true joints' own horizontal speed on the same frames (the mocap's skating), cm/s.</summary>
        public double SkatingTruthCmPerS { get; set; }

        /// <summary>
        /// <see cref="SkatingCmPerS"/> over <see cref="SkatingTruthCmPerS"/> (1: no more than the mocap); 0 when the
        /// mocap has none.
        /// </summary>
        public double SkatingRatio => SkatingTruthCmPerS > 0 ? SkatingCmPerS / SkatingTruthCmPerS : 0;
    }
}
