using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tools.Datasets
{
    /// <summary>
    /// Training on aligned (recording, take) pairs (<see cref="RecordingPair"/>): the targets come from the take as
    /// for any take, the inputs from the real devices instead of forward kinematics, as the runtime reads a recording
    /// offline: each sample through the <see cref="TrackerInputGuard"/> (lost tracking extrapolated, then held), the
    /// recording header's calibration offsets taken off, then interpolated at the model's ticks. The features' body
    /// size is the header calibration's (the take's rest pose without one). A pair gives the take itself only: no yaw
    /// copies, mirror or speed changes (they would need devices the wearer never wore that way).
    /// </summary>
    public static class AlignedPairs
    {
        /// <summary>The data set's source files of <paramref name="pairs"/> (the take, and its recording).</summary>
        public static IEnumerable<DatasetBuilder.SourceFile> Sources(IEnumerable<RecordingPair> pairs) =>
            (pairs ?? Enumerable.Empty<RecordingPair>()).Select(p =>
                new DatasetBuilder.SourceFile(Path.GetFullPath(p.Take), p.Name, Path.GetFullPath(p.Recording)));

        /// <summary>A pair's recording, read and checked against its take.</summary>
        internal sealed class Loaded
        {
            public TrackerRecording Recording;
            public BodyCalibration Calibration;
            public double SourceRate;
            public int FileFrame;

            /// <summary>
            /// Inputs from the recording and targets from <paramref name="motion"/> (the piece from file frame
            /// <paramref name="sourceStart"/>, at the model's rate); returns the body size the features used.
            /// </summary>
            public float Encode(SkeletalMotion motion, int sourceStart, IFeatureSet set, CanonicalPose pose,
                float[] inputs, float[] targets)
            {
                int ni = set.InputSize, no = set.OutputSize;
                set.Reset();
                set.BodySize = Calibration?.BodySize ?? BodySize.FromRestPose(motion.Skeleton);
                // As at run time: what the calibration measured, the rest unknown (0); without a calibration, the
                // take's own.
                set.Proportions = Calibration?.Proportions ?? BodyProportions.FromRestPose(motion.Skeleton);
                var guard = new TrackerInputGuard(set.BodySize);
                var cursor = new RecordingCursor(guard, Calibration, Recording.Frames,
                    PosePredictor.DefaultMaxInterpolationGap);
                double start = (sourceStart - FileFrame) / SourceRate;
                for (int f = 0; f < motion.FrameCount; f++)
                {
                    pose.SetFromMotion(motion, f);
                    cursor.At(start + f / motion.FrameRate, out var frame, out _);
                    set.EncodeInput(frame, inputs.AsSpan(f * ni, ni));
                    set.EncodeTarget(pose, targets.AsSpan(f * no, no));
                }
                return set.BodySize;
            }
        }

        /// <summary>
        /// Reads the recording of <paramref name="file"/> and checks that it is aligned to the take (one sample per
        /// canonical frame from time 0); null with <paramref name="error"/> naming the file otherwise.
        /// </summary>
        internal static Loaded Load(DatasetBuilder.SourceFile file, SkeletalMotion motion, int fileFrame,
            out string error)
        {
            error = null;
            TrackerRecording recording;
            try
            {
                if (!File.Exists(file.Recording))
                {
                    error = $"{file.Recording}: no such tracker recording (the pair's recording)";
                    return null;
                }
                recording = TrackerRecording.Read(file.Recording);
            }
            catch (Exception e) when (e is FormatException || e is IOException || e is UnauthorizedAccessException)
            {
                error = e.Message;
                return null;
            }
            double frameTime = 1 / motion.FrameRate, last = (motion.FrameCount - 1) * frameTime;
            double first = recording.Count > 0 ? recording.Frames[0].Time : double.NaN;
            double end = recording.Count > 0 ? recording.Frames[recording.Count - 1].Time : double.NaN;
            if (recording.Count != motion.FrameCount || !(Math.Abs(first) < 0.5 * frameTime) ||
                !(Math.Abs(end - last) < 0.5 * frameTime))
            {
                error = $"{file.Recording}: {recording.Count} samples from {first:0.###} to {end:0.###} s, but " +
                        $"{file.Path} has {motion.FrameCount} frames (0 to {last:0.###} s): not an aligned pair (one " +
                        "sample per frame from time 0); run 'temporalik align RECORDING TAKE' and pair its outputs";
                return null;
            }
            var recorded = recording.Header?.Calibration;
            BodyCalibration calibration = null;
            try
            {
                if (recorded != null)
                    calibration = new BodyCalibration(recorded.Offsets.Head, recorded.Offsets.LeftHand,
                        recorded.Offsets.RightHand, recorded.BodySize, recorded.ArmSpan, recorded.HipHeight);
            }
            catch (ArgumentOutOfRangeException e)
            {
                error = $"{file.Recording}: the header's calibration cannot be used: {e.Message.Split('\n')[0]}";
                return null;
            }
            return new Loaded
            {
                Recording = recording,
                Calibration = calibration,
                SourceRate = motion.FrameRate,
                FileFrame = fileFrame,
            };
        }
    }
}
