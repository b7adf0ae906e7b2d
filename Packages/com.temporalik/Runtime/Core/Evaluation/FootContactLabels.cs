using System;
using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Foot contact labels of a motion capture take: for each frame and each foot joint (ankle and toe of each foot,
    /// in <see cref="Joints"/> order, the order of <see cref="FootContacts"/>), 1 when the joint is planted, else 0.
    /// A joint touches down when it is within a height band of its local support height and slower than a speed
    /// threshold (3D speed), and lifts off above a factor of both (hysteresis); contacts shorter than a minimum
    /// duration are dropped. Thresholds are relative to the body size (<see cref="FootContactLabelSettings"/>).
    /// </summary>
    /// <remarks>
    /// The support height is each joint's own, so the ankle's (standing a few centimetres above the sole) and the
    /// toe's need no skeleton measurement, and it is local, so takes on a raised floor, a ramp or stairs work: at each
    /// frame it is the larger of a low percentile of the joint's height over the half window before the frame and
    /// over the half window after it. A foot standing on a step has the lower step only on one side of it (before, on
    /// the way up; after, on the way down), so the larger of the two is the step it stands on; on a flat floor both
    /// are the floor. The half windows are short (<see cref="FootContactLabelSettings.SupportWindowSeconds"/>), so a
    /// foot that stands on a box only briefly still finds it; the price is that a joint held still in the air for
    /// longer than a half window (or at the very start or end of a take, where the windows end) is its own support
    /// and is labelled planted, which costs little: a lock of a foot that does not move keeps it where it is.
    /// </remarks>
    public static class FootContactLabels
    {
        /// <summary>Joints labelled, per frame: left ankle, left toe, right ankle, right toe.</summary>
        public static readonly IReadOnlyList<int> Joints = new[]
        {
            CanonicalSkeleton.LeftFoot, CanonicalSkeleton.LeftToeBase,
            CanonicalSkeleton.RightFoot, CanonicalSkeleton.RightToeBase,
        };

        /// <summary>Joints labelled per frame (<see cref="FootContacts.Count"/>).</summary>
        public const int JointCount = FootContacts.Count;

        // Speeds are central differences over about this span (at least one frame each side), so frame rate and
        // marker noise change them little.
        const double k_SpeedSpanSeconds = 0.03;

        /// <summary>
        /// Labels of a canonical motion, with the body size measured from its rest pose
        /// (<see cref="BodySize.FromRestPose"/>): <c>FrameCount</c> × <see cref="JointCount"/> values, frame-major.
        /// </summary>
        public static float[] Label(SkeletalMotion motion, in FootContactLabelSettings settings)
        {
            if (motion == null) throw new ArgumentNullException(nameof(motion));
            var labels = new float[motion.FrameCount * JointCount];
            Label(motion, BodySize.FromRestPose(motion.Skeleton), settings, labels);
            return labels;
        }

        /// <summary>
        /// Labels of a canonical motion (<see cref="CanonicalSkeleton"/> joints) into <paramref name="labels"/>
        /// (<c>FrameCount</c> × <see cref="JointCount"/>, frame-major).
        /// </summary>
        public static void Label(SkeletalMotion motion, float bodySize, in FootContactLabelSettings settings,
            Span<float> labels)
        {
            if (motion == null) throw new ArgumentNullException(nameof(motion));
            var positions = new Vector3[motion.FrameCount * JointCount];
            FootPositions(motion, positions);
            Label(positions, motion.FrameCount, motion.FrameRate, bodySize, settings, labels);
        }

        /// <summary>
        /// The global positions of the labelled joints (<see cref="Joints"/>) in every frame of a canonical motion, by
        /// forward kinematics: <c>FrameCount</c> × <see cref="JointCount"/>, frame-major.
        /// </summary>
        public static void FootPositions(SkeletalMotion motion, Span<Vector3> destination)
        {
            if (motion == null) throw new ArgumentNullException(nameof(motion));
            if (destination.Length < motion.FrameCount * JointCount)
                throw new ArgumentException(
                    $"expected room for {motion.FrameCount} frames x {JointCount} joints, got {destination.Length}",
                    nameof(destination));
            var pose = new CanonicalPose(motion.Skeleton);
            for (int f = 0; f < motion.FrameCount; f++)
            {
                pose.SetFromMotion(motion, f);
                for (int i = 0; i < JointCount; i++) destination[f * JointCount + i] = pose.GlobalPositions[Joints[i]];
            }
        }

        /// <summary>
        /// Labels from the global positions of the labelled joints.
        /// </summary>
        /// <param name="positions">
        /// <paramref name="frameCount"/> × <see cref="JointCount"/> world positions (metres, +Y up), frame-major, in
        /// <see cref="Joints"/> order.
        /// </param>
        /// <param name="frameCount">Frames of the take.</param>
        /// <param name="frameRate">Frames per second.</param>
        /// <param name="bodySize">The performer's standing head height, metres (<see cref="BodySize"/>).</param>
        /// <param name="settings">Thresholds (<see cref="FootContactLabelSettings.Default"/>).</param>
        /// <param name="labels">Receives 0 or 1 per frame and joint, laid out as <paramref name="positions"/>.</param>
        public static void Label(ReadOnlySpan<Vector3> positions, int frameCount, double frameRate, float bodySize,
            in FootContactLabelSettings settings, Span<float> labels)
        {
            if (frameCount < 0)
                throw new ArgumentOutOfRangeException(nameof(frameCount), frameCount, "must be 0 or more");
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "must be positive and finite");
            if (!BodySize.IsPlausible(bodySize))
                throw new ArgumentOutOfRangeException(nameof(bodySize), bodySize,
                    $"expected a standing head height between {BodySize.MinMetres} and {BodySize.MaxMetres} m");
            settings.Validate();
            int n = frameCount * JointCount;
            if (positions.Length < n)
                throw new ArgumentException(
                    $"expected {frameCount} frames x {JointCount} joint positions, got {positions.Length}",
                    nameof(positions));
            if (labels.Length < n)
                throw new ArgumentException($"expected room for {frameCount} frames x {JointCount} labels, got " +
                    $"{labels.Length}", nameof(labels));
            for (int i = 0; i < n; i++)
            {
                var p = positions[i];
                if (!(float.IsFinite(p.X) && float.IsFinite(p.Y) && float.IsFinite(p.Z)))
                    throw new ArgumentException(
                        $"frame {i / JointCount}, joint {CanonicalSkeleton.JointNames[Joints[i % JointCount]]}: " +
                        $"expected a finite position, found {p}", nameof(positions));
            }
            if (frameCount == 0) return;

            float band = settings.HeightBand * bodySize, speedLimit = settings.Speed * bodySize;
            float releaseBand = band * settings.ReleaseFactor, releaseSpeed = speedLimit * settings.ReleaseFactor;
            int half = Math.Max(1, (int)Math.Round(settings.SupportWindowSeconds * frameRate));
            int span = Math.Max(1, (int)Math.Round(k_SpeedSpanSeconds * frameRate / 2));
            int minFrames = (int)Math.Ceiling(settings.MinContactSeconds * frameRate - 1e-6);

            var heights = new float[frameCount];
            var before = new float[frameCount];
            var after = new float[frameCount];
            var window = new float[Math.Min(frameCount, half + 1)];
            for (int joint = 0; joint < JointCount; joint++)
            {
                for (int f = 0; f < frameCount; f++) heights[f] = positions[f * JointCount + joint].Y;
                RunningPercentile(heights, half, 0, settings.SupportPercentile, before, window);
                RunningPercentile(heights, 0, half, settings.SupportPercentile, after, window);

                bool contact = false;
                for (int f = 0; f < frameCount; f++)
                {
                    float height = heights[f] - Math.Max(before[f], after[f]);
                    int a = Math.Max(0, f - span), b = Math.Min(frameCount - 1, f + span);
                    float speed = b > a
                        ? (float)(Vector3.Distance(positions[b * JointCount + joint], positions[a * JointCount + joint])
                            * frameRate / (b - a))
                        : 0;
                    contact = contact
                        ? height <= releaseBand && speed <= releaseSpeed
                        : height < band && speed < speedLimit;
                    labels[f * JointCount + joint] = contact ? 1 : 0;
                }
                DropShortContacts(labels, frameCount, joint, minFrames);
            }
        }

        // Contacts (runs of 1) of fewer than minFrames frames become 0.
        static void DropShortContacts(Span<float> labels, int frameCount, int joint, int minFrames)
        {
            int start = -1;
            for (int f = 0; f <= frameCount; f++)
            {
                bool on = f < frameCount && labels[f * JointCount + joint] > 0;
                if (on && start < 0) start = f;
                else if (!on && start >= 0)
                {
                    if (f - start < minFrames)
                        for (int g = start; g < f; g++) labels[g * JointCount + joint] = 0;
                    start = -1;
                }
            }
        }

        // output[t] = the q-th percentile (nearest rank) of values over frames [t - before, t + after], clipped to the
        // take, kept in a sorted window that slides one frame at a time (leaving values go before entering ones, so
        // the window never holds more than before + after + 1).
        static void RunningPercentile(float[] values, int before, int after, float q, float[] output, float[] window)
        {
            int n = values.Length, count = 0, lo = 0, hi = -1;
            for (int t = 0; t < n; t++)
            {
                int newHi = Math.Min(n - 1, t + after), newLo = Math.Max(0, t - before);
                while (lo < newLo)
                {
                    int at = Array.BinarySearch(window, 0, count, values[lo]);
                    Array.Copy(window, at + 1, window, at, count - at - 1);
                    count--;
                    lo++;
                }
                while (hi < newHi)
                {
                    hi++;
                    int at = Array.BinarySearch(window, 0, count, values[hi]);
                    if (at < 0) at = ~at;
                    Array.Copy(window, at, window, at + 1, count - at);
                    window[at] = values[hi];
                    count++;
                }
                output[t] = window[(int)Math.Round(q * (count - 1))];
            }
        }
    }
}
