namespace TemporalIK.Tools.Prediction
{
    /// <summary>What <see cref="PostProcessedPrediction.Predict"/> reports as it steps a recording.</summary>
    public readonly struct PredictionProgress
    {
        /// <summary>A report after <paramref name="ticksDone"/> of <paramref name="tickCount"/> model ticks.</summary>
        public PredictionProgress(int ticksDone, int tickCount)
        {
            TicksDone = ticksDone;
            TickCount = tickCount;
        }

        /// <summary>Model ticks stepped and post-processed so far.</summary>
        public int TicksDone { get; }

        /// <summary>Model ticks in the recording (frames of the motion).</summary>
        public int TickCount { get; }
    }
}
