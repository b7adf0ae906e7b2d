using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Tools.Prediction
{
    /// <summary>
    /// A tracker recording predicted as the Unity driver shows it: the recording resampled to the model's rate,
    /// <see cref="PosePredictor.Step"/> once per tick with carried state, and each tick's pose through a
    /// <see cref="PoseProcessor"/> (smoothing, head and hand pins, grounding with foot locks) fed the tick's guarded,
    /// calibrated joint poses and the model's foot contacts. What <c>temporalik predict --post</c> runs.
    /// </summary>
    /// <remarks>
    /// Ticks and repairs are those of
    /// <see cref="PosePredictor.PredictRecording(IReadOnlyList{TrackerFrame}, out DeviceTracking[], double)"/>: ticks
    /// <see cref="PosePredictor.TickPeriod"/> apart from the first sample's time to the last's; each tick's devices
    /// interpolated between the samples around it (positions linear, rotations slerped); the later of two same-time
    /// samples wins; across a gap longer than the longest interpolated one the devices are held at the sample before
    /// it. As at run time the interpolated device sample then goes through the predictor's guard and calibration
    /// (PredictRecording guards the samples before interpolating), so the raw network differs from it by float
    /// rounding on a clean recording.
    /// </remarks>
    public static class PostProcessedPrediction
    {
        static readonly string[] s_KnownStages = PostProcessingConfigurations.Stages.Split(", ");

        /// <summary>
        /// The settings of one <c>--post</c> configuration (a stage of
        /// <see cref="PostProcessingConfigurations.Stages"/>, or several joined by '+'), with <c>--post-set</c>
        /// FIELD=VALUE overrides applied to <see cref="PoseProcessorSettings.Default"/>; null for <c>none</c> (the
        /// network alone). The overrides are checked for <c>none</c> too.
        /// </summary>
        /// <exception cref="ArgumentException">An unknown stage (the message lists the known ones), more than one
        /// configuration, or an override that names no field or gives a value out of range.</exception>
        public static PoseProcessorSettings? Configuration(string name, IEnumerable<string> overrides = null)
        {
            var defaults = PostProcessingConfigurations.Override(PoseProcessorSettings.Default, overrides);
            var known = $"{string.Join(", ", s_KnownStages)}, stages joined by '+' (e.g. pin+ground)";
            if (string.IsNullOrWhiteSpace(name))
                throw new ArgumentException($"--post needs a configuration: one of {known}");
            if (name.Contains(','))
                throw new ArgumentException(
                    $"--post takes one configuration, got '{name}': one of {known} (eval --post compares several)");
            var stages = name.Split('+', StringSplitOptions.TrimEntries);
            foreach (var stage in stages)
            {
                if (!s_KnownStages.Contains(stage.ToLowerInvariant()))
                    throw new ArgumentException(
                        $"--post: unknown stage '{stage}' in '{name}'; expected one of {known}");
                if (stages.Length > 1 && stage.Equals("none", StringComparison.OrdinalIgnoreCase))
                    throw new ArgumentException(
                        $"--post: 'none' is the network alone and joins no stage, got '{name}'");
            }
            return PostProcessingConfigurations.Parse(name, defaults)[0].settings;
        }

        /// <summary>
        /// Steps <paramref name="samples"/> through <paramref name="predictor"/> from a fresh state
        /// (<see cref="PosePredictor.Reset"/> first; the predictor is left at the recording's last tick) and writes
        /// each tick's post-processed pose.
        /// </summary>
        /// <param name="predictor">The model, its body size and calibration set.</param>
        /// <param name="samples">The recording's samples in time order (device poses, runtime space).</param>
        /// <param name="settings">The post-processing stages and their parameters.</param>
        /// <param name="progress">Told of the ticks done, about once per second of motion and at the end.</param>
        /// <param name="maxInterpolationGap">Longest gap, in seconds, interpolated across.</param>
        /// <returns>The processed motion on the predictor's skeleton at its frame rate; frame 0 is at the first
        /// sample's time.</returns>
        /// <exception cref="ArgumentException">No samples, or a time that is not finite or goes backwards (the message
        /// names the sample), or settings out of range.</exception>
        public static SkeletalMotion Predict(PosePredictor predictor, IReadOnlyList<TrackerFrame> samples,
            PoseProcessorSettings settings, IProgress<PredictionProgress> progress = null,
            double maxInterpolationGap = PosePredictor.DefaultMaxInterpolationGap)
        {
            if (predictor == null) throw new ArgumentNullException(nameof(predictor));
            if (samples == null) throw new ArgumentNullException(nameof(samples));
            if (samples.Count == 0) throw new ArgumentException("the recording has no samples", nameof(samples));
            if (!(maxInterpolationGap > 0))
                throw new ArgumentOutOfRangeException(nameof(maxInterpolationGap), maxInterpolationGap,
                    "must be positive");
            PosePredictor.CheckTimes(samples);
            var processor = new PoseProcessor(settings);

            double start = samples[0].Time, end = samples[samples.Count - 1].Time, period = predictor.TickPeriod;
            long tickCount = (long)Math.Floor((end - start) * predictor.FrameRate + 1e-6) + 1;
            const int joints = CanonicalSkeleton.JointCount;
            if (tickCount * joints > int.MaxValue)
                throw new ArgumentException(
                    $"the recording lasts {end - start:0.#} s, more ticks than one motion can hold; split it",
                    nameof(samples));
            int ticks = (int)tickCount;

            predictor.Reset();
            // The predictor's own offline repairs (RecordingCursor: guard, calibration, interpolation at each tick):
            // the joint poses it steps on are those the Unity driver pins to.
            var cursor = new RecordingCursor(new TrackerInputGuard(predictor.BodySize), predictor.Calibration, samples,
                maxInterpolationGap);
            var skeleton = predictor.Skeleton;
            var pose = new CanonicalPose(skeleton);
            var offsets = skeleton.RestOffsets;
            var positions = new Vector3[ticks * joints];
            var rotations = new Quaternion[ticks * joints];
            int reportEvery = Math.Max(1, (int)Math.Round(predictor.FrameRate));
            for (int k = 0; k < ticks; k++)
            {
                cursor.At(start + k * period, out var fed, out var tracking);
                predictor.StepPrepared(fed, tracking);
                var predicted = predictor.Pose;
                pose.RootPosition = predicted.RootPosition;
                Array.Copy(predicted.LocalRotations, pose.LocalRotations, joints);
                pose.ComputeGlobals();
                processor.Process(pose, fed, k == 0 ? 0f : (float)period, predictor.Contacts);

                int at = k * joints;
                positions[at] = pose.RootPosition;
                for (int j = 1; j < joints; j++) positions[at + j] = offsets[j];
                Array.Copy(pose.LocalRotations, 0, rotations, at, joints);
                if (progress != null && ((k + 1) % reportEvery == 0 || k + 1 == ticks))
                    progress.Report(new PredictionProgress(k + 1, ticks));
            }
            return new SkeletalMotion(skeleton, predictor.FrameRate, ticks, positions, rotations);
        }
    }
}
