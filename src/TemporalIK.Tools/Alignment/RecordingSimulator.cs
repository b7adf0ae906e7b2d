using System;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// A tracker recording as devices worn during a mocap take would have made it (<see cref="RecordingSimulation"/>):
    /// sampled at even take times, each device the forward kinematics of its joint moved by its offset, placed in the
    /// tracking space, with noise; stamped by a clock that starts elsewhere, drifts and may drop stretches. For testing
    /// alignment, offsets and training on pairs with known answers.
    /// </summary>
    public static class RecordingSimulator
    {
        /// <summary>The recording of <paramref name="take"/> that <paramref name="simulation"/> describes.</summary>
        public static TrackerRecording Simulate(MocapTake take, RecordingSimulation simulation)
        {
            if (take == null) throw new ArgumentNullException(nameof(take));
            var s = simulation ?? new RecordingSimulation();
            if (!(s.Rate > 0)) throw new ArgumentException($"the sample rate must be positive, found {s.Rate}");
            var motion = take.Motion;
            double takeStart = take.TimeOf(0), takeEnd = take.TimeOf(take.FrameCount - 1);
            if (s.Start < takeStart || s.Start > takeEnd)
                throw new ArgumentException($"the recording's start {s.Start} s is outside {take.Path}'s frames " +
                                            $"({takeStart}-{takeEnd} s)");
            double end = Math.Min(takeEnd, s.Start + s.Duration);
            var random = new Random(s.Seed);
            var space = Quaternion.CreateFromAxisAngle(Vector3.UnitY, (float)(s.SpaceYawDegrees * Math.PI / 180));
            var move = new Vector3(s.SpaceMove.X, 0, s.SpaceMove.Z);
            int joints = motion.Skeleton.JointCount;
            var local = new Vector3[joints];
            var localRotations = new Quaternion[joints];
            var global = new Vector3[joints];
            var globalRotations = new Quaternion[joints];
            int[] index = { CanonicalSkeleton.Head, CanonicalSkeleton.LeftHand, CanonicalSkeleton.RightHand };
            var recording = new TrackerRecording();
            double scale = 1 + s.ClockPpm * 1e-6;
            for (long i = 0; ; i++)
            {
                double time = s.Start + i / s.Rate;
                if (time > end + 1e-9) break;
                double lost = 0;
                bool dropped = false;
                foreach (var (at, seconds) in s.Drops)
                {
                    double from = s.Start + at;
                    if (time >= from + seconds) lost += seconds;
                    else if (time >= from) dropped = true;
                }
                if (dropped) continue;
                MotionSampler.Sample(motion, Math.Min(time - takeStart, (motion.FrameCount - 1) / motion.FrameRate),
                    false, local, localRotations);
                ForwardKinematics.Compute(motion.Skeleton, local, localRotations, global, globalRotations);
                var frame = new TrackerFrame { Time = s.ClockStart + (time - s.Start - lost) * scale };
                for (int d = 0; d < 3; d++)
                {
                    var device = (TrackerDevice)d;
                    var pose = s.Offsets[device].Apply(global[index[d]], globalRotations[index[d]]);
                    var noise = new Vector3((float)Gaussian(random), (float)Gaussian(random), (float)Gaussian(random));
                    pose.Position = Vector3.Transform(pose.Position, space) + move + noise * (float)s.PositionNoise;
                    pose.Rotation =
                        Quaternion.Normalize(space * pose.Rotation * Jitter(random, s.RotationNoiseDegrees));
                    frame[device] = pose;
                }
                recording.Frames.Add(frame);
            }
            if (s.RecordCalibration)
                recording.Header = new TrackerRecordingHeader
                {
                    Take = "simulated from " + take.Path,
                    DisplayRate = s.Rate,
                    Calibration = new RecordedCalibration(BodySize.FromRestPose(motion.Skeleton), 0, s.Offsets),
                };
            return recording;
        }

        static double Gaussian(Random random) =>
            Math.Sqrt(-2 * Math.Log(1 - random.NextDouble())) * Math.Cos(2 * Math.PI * random.NextDouble());

        static Quaternion Jitter(Random random, double sigmaDegrees)
        {
            if (!(sigmaDegrees > 0)) return Quaternion.Identity;
            var axis = Vector3.Normalize(new Vector3((float)Gaussian(random), (float)Gaussian(random),
                (float)Gaussian(random)));
            return Quaternion.CreateFromAxisAngle(axis, (float)(Gaussian(random) * sigmaDegrees * Math.PI / 180));
        }
    }
}
