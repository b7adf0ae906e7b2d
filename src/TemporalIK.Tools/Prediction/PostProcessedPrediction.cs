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
            CheckTimes(samples);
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
            // A guard beside the predictor's, fed the same frames, gives the joint poses the network was fed (the
            // predictor keeps them to itself): the poses the Unity driver pins to.
            var guard = new TrackerInputGuard(predictor.BodySize);
            var calibration = predictor.Calibration;
            var skeleton = predictor.Skeleton;
            var pose = new CanonicalPose(skeleton);
            var offsets = skeleton.RestOffsets;
            var positions = new Vector3[ticks * joints];
            var rotations = new Quaternion[ticks * joints];
            int reportEvery = Math.Max(1, (int)Math.Round(predictor.FrameRate));

            int b = 0, last = samples.Count - 1;
            for (int k = 0; k < ticks; k++)
            {
                double time = start + k * period;
                // b: the first sample at or after the tick (the last sample at the end), the latest of its time.
                while (b < last && samples[b].Time < time) b++;
                while (b < last && samples[b + 1].Time == samples[b].Time) b++;
                DevicesAt(samples, b, time, maxInterpolationGap, out var devices);

                predictor.Step(devices);
                guard.Apply(devices, out var clean, out _);
                var fed = clean;
                if (calibration != null) calibration.Apply(clean, out fed);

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

        // The devices at a tick: sample b when the tick is at or past it, else interpolated from the sample before it
        // (the latest of its time), or held at that one across a gap too long to interpolate.
        static void DevicesAt(IReadOnlyList<TrackerFrame> samples, int b, double time, double maxGap,
            out TrackerFrame frame)
        {
            var after = samples[b];
            int a = b - 1;
            while (a >= 0 && samples[a].Time == after.Time) a--;
            if (a < 0 || time >= after.Time)
            {
                frame = after;
            }
            else
            {
                var before = samples[a];
                double gap = after.Time - before.Time;
                if (gap > maxGap)
                {
                    frame = before;
                }
                else
                {
                    float t = (float)((time - before.Time) / gap);
                    frame.Head = Interpolate(before.Head, after.Head, t);
                    frame.LeftHand = Interpolate(before.LeftHand, after.LeftHand, t);
                    frame.RightHand = Interpolate(before.RightHand, after.RightHand, t);
                }
            }
            frame.Time = time;
        }

        static TrackerPose Interpolate(in TrackerPose a, in TrackerPose b, float t) => new TrackerPose(
            Vector3.Lerp(a.Position, b.Position, t),
            Quaternion.Normalize(Quaternion.Slerp(a.Rotation, b.Rotation, t)), // Slerp takes the shorter arc
            a.IsTracked && b.IsTracked);

        static void CheckTimes(IReadOnlyList<TrackerFrame> samples)
        {
            double previous = double.NegativeInfinity;
            for (int i = 0; i < samples.Count; i++)
            {
                double t = samples[i].Time;
                if (!double.IsFinite(t))
                    throw new ArgumentException(
                        $"sample {i} has time {t}; every sample needs a finite time in seconds", nameof(samples));
                if (t < previous)
                    throw new ArgumentException(
                        $"sample {i} at {t:0.######} s comes before sample {i - 1} at {previous:0.######} s; " +
                        "times must not go backwards (sort the samples or fix the recording's clock)", nameof(samples));
                previous = t;
            }
        }
    }
}
