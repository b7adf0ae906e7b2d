using System;
using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Inference
{
    public sealed partial class PosePredictor
    {
        /// <summary>Longest gap between two samples that offline prediction interpolates across (seconds).</summary>
        public const double DefaultMaxInterpolationGap = TrackerFrameInterpolation.DefaultMaxGap;

        /// <summary>Predicts a whole recording offline; see
        /// <see cref="PredictRecording(IReadOnlyList{TrackerFrame}, out DeviceTracking[], double)"/>.</summary>
        public SkeletalMotion PredictRecording(TrackerRecording recording)
        {
            if (recording == null) throw new ArgumentNullException(nameof(recording));
            return PredictRecording(recording.Frames, out _);
        }

        /// <summary>
        /// Predicts a whole recording offline at the model's frame rate, from a fresh state (the stepping state of
        /// this instance is not touched), through the whole-sequence path, much faster than stepping it tick by tick:
        /// with <see cref="Segmentation"/> sequential the same results as stepping a float model; by default a
        /// recording longer than eight warm-ups (32 s at 50 Hz) runs as segments side by side
        /// (<see cref="SequenceSegmentation"/>), within a small measured distance of the sequential pass.
        /// </summary>
        /// <remarks>
        /// Ticks are <see cref="TickPeriod"/> apart from the first sample's time to the last's. Each tick's input is
        /// interpolated between the samples around it (positions linear, rotations slerped) after the samples went
        /// through the <see cref="TrackerInputGuard"/> and the calibration. Repairs, documented: a sample with the same
        /// time as the one before replaces it (the later wins); across a gap longer than
        /// <paramref name="maxInterpolationGap"/> the devices are held at the last sample before it, flagged
        /// <see cref="TrackingStatus.Held"/>. A time that is not finite or goes backwards is an error.
        /// </remarks>
        /// <param name="samples">The recording's samples in time order (device poses, runtime space).</param>
        /// <param name="tracking">Per tick, how each device's pose was obtained.</param>
        /// <param name="maxInterpolationGap">Longest gap, in seconds, interpolated across.</param>
        /// <returns>The predicted motion on <see cref="Skeleton"/> at <see cref="FrameRate"/>; its frame 0 is at the
        /// first sample's time.</returns>
        /// <exception cref="ArgumentException">No samples, or a time that is not finite or goes backwards (the message
        /// names the sample).</exception>
        public SkeletalMotion PredictRecording(IReadOnlyList<TrackerFrame> samples, out DeviceTracking[] tracking,
            double maxInterpolationGap = DefaultMaxInterpolationGap)
        {
            // Dispose on another thread waits for the native calls to finish (see the class remarks).
            Enter();
            try
            {
                return PredictRecordingEntered(samples, out tracking, maxInterpolationGap);
            }
            finally
            {
                Exit();
            }
        }

        SkeletalMotion PredictRecordingEntered(IReadOnlyList<TrackerFrame> samples, out DeviceTracking[] tracking,
            double maxInterpolationGap)
        {
            ThrowIfDisposed();
            if (samples == null) throw new ArgumentNullException(nameof(samples));
            if (samples.Count == 0) throw new ArgumentException("the recording has no samples", nameof(samples));
            CheckTimes(samples);

            double start = samples[0].Time, end = samples[samples.Count - 1].Time, period = TickPeriod;
            long tickCount = (long)Math.Floor((end - start) * FrameRate + 1e-6) + 1;
            int joints = CanonicalSkeleton.JointCount;
            if (tickCount * Math.Max(joints, Math.Max(m_Lstm.InputSize, m_Lstm.OutputSize)) > int.MaxValue)
                throw new ArgumentException(
                    $"the recording lasts {end - start:0.#} s, more ticks than one motion can hold; split it",
                    nameof(samples));
            int ticks = (int)tickCount;

            // A private pipeline: its own guard, encoder, decoder (which replays the encoder's ticks to get the same
            // frames of reference) and recurrent state, so the real-time state of this instance stays as it was.
            var guard = new TrackerInputGuard(m_BodySize, m_Guard.ExtrapolationSeconds);
            var encoder = Metadata.CreateFeatureSet();
            var decoder = Metadata.CreateFeatureSet();
            encoder.BodySize = m_BodySize;
            decoder.BodySize = m_BodySize;
            encoder.Proportions = m_Proportions;
            decoder.Proportions = m_Proportions;
            var pose = new CanonicalPose(m_Skeleton);
            var lastGood = new CanonicalPose(m_Skeleton);
            int fin = m_Lstm.InputSize, fout = m_Lstm.OutputSize;
            var x = new float[ticks * fin];
            var y = new float[ticks * fout];
            var scratch = new float[fin];
            var frames = new TrackerFrame[ticks];

            var positions = new Vector3[ticks * joints];
            var rotations = new Quaternion[ticks * joints];
            tracking = new DeviceTracking[ticks];

            // Every tick's features first (the encoder is stateful: velocities), then the network over all of them,
            // in segments side by side when Segmentation allows, then the decode.
            var cursor = new RecordingCursor(guard, m_Calibration, samples, maxInterpolationGap);
            for (int k = 0; k < ticks; k++)
            {
                cursor.At(start + k * period, out frames[k], out tracking[k]);
                encoder.EncodeInput(frames[k], x.AsSpan(k * fin, fin));
            }
            m_Lstm.RunSegmented(x, y, Segmentation);
            var offsets = m_Skeleton.RestOffsets;
            for (int k = 0; k < ticks; k++)
            {
                decoder.EncodeInput(frames[k], scratch);
                var output = new ReadOnlySpan<float>(y, k * fout, fout);
                bool ok = AllFinite(output);
                if (ok)
                {
                    decoder.DecodeOutput(output, pose);
                    ok = AllFinite(pose);
                }
                if (ok) CopyPose(pose, lastGood);
                int at = k * joints;
                positions[at] = lastGood.RootPosition;
                for (int j = 1; j < joints; j++) positions[at + j] = offsets[j];
                Array.Copy(lastGood.LocalRotations, 0, rotations, at, joints);
            }
            return new SkeletalMotion(m_Skeleton, FrameRate, ticks, positions, rotations);
        }

        // Refuses a recording whose times are not finite or go backwards, naming the sample.
        internal static void CheckTimes(IReadOnlyList<TrackerFrame> samples)
        {
            double previous = double.NegativeInfinity;
            for (int i = 0; i < samples.Count; i++)
            {
                double t = samples[i].Time;
                if (double.IsNaN(t) || double.IsInfinity(t))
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
