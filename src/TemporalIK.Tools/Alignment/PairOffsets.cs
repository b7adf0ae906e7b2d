using System;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// The device offsets of a recording made with a mocap suit on: every take frame the recording covers gives each
    /// tracked device's pose (interpolated at the frame's recording time) and its joint's pose, and
    /// <see cref="DeviceOffsetSolver"/> solves them.
    /// </summary>
    public static class PairOffsets
    {
        /// <summary>
        /// The clock of a pair <see cref="AlignedPair"/> wrote: recording time k / frame rate is canonical frame k.
        /// </summary>
        public static ClockModel AlignedClock(MocapTake take)
        {
            if (take == null) throw new ArgumentNullException(nameof(take));
            return new ClockModel(1, new[]
            {
                new ClockSegment
                {
                    Start = double.NegativeInfinity, End = double.PositiveInfinity, Offset = take.TimeOf(0),
                },
            });
        }

        /// <summary>
        /// A copy of <paramref name="recording"/> in the take's space: every device pose moved by the inverse of the
        /// solved space transform (the turn and the floor move), tracked flags and times kept. Its header is the
        /// recording's with <paramref name="calibration"/> as the calibration (null: the header's own is kept).
        /// A pair for training must be in one space: the targets are read in the frame the devices' head gives.
        /// </summary>
        public static TrackerRecording IntoTakeSpace(TrackerRecording recording, DeviceOffsetSolution solution,
            RecordedCalibration calibration)
        {
            var inverse = System.Numerics.Quaternion.Conjugate(solution.SpaceRotation);
            var move = solution.SpaceTranslation;
            var result = new TrackerRecording();
            result.Frames.Capacity = recording.Count;
            foreach (var frame in recording.Frames)
            {
                var moved = frame;
                for (int d = 0; d < 3; d++)
                {
                    var device = (TrackerDevice)d;
                    var pose = frame[device];
                    pose.Position = System.Numerics.Vector3.Transform(pose.Position - move, inverse);
                    var q = inverse * pose.Rotation;
                    if (q.LengthSquared() > 1e-12f) pose.Rotation = System.Numerics.Quaternion.Normalize(q);
                    moved[device] = pose;
                }
                result.Frames.Add(moved);
            }
            result.Header = recording.Header?.Clone() ?? new TrackerRecordingHeader();
            if (calibration != null) result.Header.Calibration = calibration;
            return result;
        }

        /// <summary>
        /// Solves the offsets over take frames <paramref name="first"/> to <paramref name="last"/> placed on the
        /// recording by <paramref name="clock"/>; <paramref name="sameSpace"/> takes the mocap's space for the tracking
        /// space instead of solving the turn and move between them.
        /// </summary>
        public static DeviceOffsetSolution Solve(TrackerRecording recording, MocapTake take, ClockModel clock,
            int first, int last, bool sameSpace)
        {
            var alignment = new AlignmentResult { Clock = clock, FirstFrame = first, LastFrame = last };
            var resampled = AlignedPair.Resample(recording, take, alignment);
            var solver = new DeviceOffsetSolver(sameSpace);
            for (int f = first; f <= last; f++)
            {
                var frame = resampled.Frames[f - first];
                for (int d = 0; d < 3; d++)
                {
                    var device = (TrackerDevice)d;
                    solver.Add(device, frame[device], take.JointPosition(device, f), take.JointRotation(device, f));
                }
            }
            return solver.Solve();
        }
    }
}
