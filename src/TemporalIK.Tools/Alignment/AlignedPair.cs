using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// The aligned, trimmed pair <c>temporalik align</c> writes: the recording resampled onto the take's frames over
    /// the overlap (sample k at time k / frame rate is the devices at the cut take's k-th frame, as the canonical
    /// loader counts them), and the take cut to those frames, as written (a synthetic first frame its rig drops is
    /// kept in front).
    /// </summary>
    public static class AlignedPair
    {
        /// <summary>
        /// The recording at each take frame from <see cref="AlignmentResult.FirstFrame"/> to
        /// <see cref="AlignmentResult.LastFrame"/>: positions interpolated linearly and rotations by slerp between the
        /// samples around the frame's recording time. A device lost at either sample, a gap longer than
        /// <paramref name="maxGap"/>, a frame outside the recording or in a dropped stretch is written lost (the pose
        /// of
        /// the nearest sample, tracked 0). The header is the recording's, its display rate the take's frame rate.
        /// </summary>
        public static TrackerRecording Resample(TrackerRecording recording, MocapTake take, AlignmentResult alignment,
            double maxGap = 0.25)
        {
            var frames = recording.Frames;
            var result = new TrackerRecording();
            result.Frames.Capacity = alignment.LastFrame - alignment.FirstFrame + 1;
            int j = 0;
            for (int f = alignment.FirstFrame; f <= alignment.LastFrame; f++)
            {
                double time = (f - alignment.FirstFrame) / take.FrameRate;
                TrackerFrame frame;
                if (alignment.Clock.TryToRecording(take.TimeOf(f), out double t))
                {
                    while (j + 1 < frames.Count && frames[j + 1].Time <= t) j++;
                    frame = At(frames, j, t, maxGap);
                }
                else
                {
                    while (j + 1 < frames.Count && frames[j + 1].Time <= t) j++;
                    frame = Lost(frames[j]);
                }
                frame.Time = time;
                result.Frames.Add(frame);
            }
            var header = recording.Header?.Clone() ?? new TrackerRecordingHeader();
            header.DisplayRate = take.FrameRate;
            result.Header = header;
            return result;
        }

        /// <summary>The take's file frames of canonical frames <paramref name="first"/> to <paramref
        /// name="last"/>.</summary>
        public static BvhDocument Cut(MocapTake take, int first, int last)
        {
            if (first < 0 || last >= take.FrameCount || last < first)
                throw new ArgumentOutOfRangeException(nameof(first),
                    $"frames {first}-{last} are not within the take's {take.FrameCount}");
            var document = take.Document;
            int channels = document.ChannelCount, lead = take.FirstFrame, count = last - first + 1 + lead;
            var motion = new float[count * channels];
            if (lead > 0) Array.Copy(document.Motion, 0, motion, 0, lead * channels);
            Array.Copy(document.Motion, (first + lead) * channels, motion, lead * channels,
                (last - first + 1) * channels);
            return new BvhDocument(document.SourceName, document.Joints, channels, count, document.FrameTime, motion);
        }

        /// <summary>Writes both files of the pair (folders created as needed).</summary>
        public static void Write(TrackerRecording recording, MocapTake take, AlignmentResult alignment,
            string recordingPath, string takePath)
        {
            foreach (var path in new[] { recordingPath, takePath })
            {
                var folder = Path.GetDirectoryName(Path.GetFullPath(path));
                if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
            }
            Resample(recording, take, alignment).Write(recordingPath);
            BvhWriter.Write(Cut(take, alignment.FirstFrame, alignment.LastFrame), takePath);
        }

        static TrackerFrame At(List<TrackerFrame> frames, int j, double t, double maxGap)
        {
            var a = frames[j];
            if (j + 1 >= frames.Count || t < a.Time)
            {
                // Past the last sample or before the first: exact at a sample, otherwise lost.
                return Math.Abs(t - a.Time) < 1e-9 ? a : Lost(a);
            }
            var b = frames[j + 1];
            double gap = b.Time - a.Time;
            float w = (float)((t - a.Time) / gap);
            var frame = new TrackerFrame();
            for (int d = 0; d < 3; d++)
            {
                var device = (TrackerDevice)d;
                TrackerPose pa = a[device], pb = b[device];
                if (gap <= maxGap && TrackerInputGuard.IsUsable(pa) && TrackerInputGuard.IsUsable(pb))
                    frame[device] = new TrackerPose(Vector3.Lerp(pa.Position, pb.Position, w),
                        Quaternion.Normalize(Quaternion.Slerp(pa.Rotation, pb.Rotation, w)));
                else
                {
                    var nearest = w < 0.5f ? pa : pb;
                    nearest.IsTracked = false;
                    frame[device] = nearest;
                }
            }
            return frame;
        }

        static TrackerFrame Lost(TrackerFrame frame)
        {
            for (int d = 0; d < 3; d++)
            {
                var pose = frame[(TrackerDevice)d];
                pose.IsTracked = false;
                frame[(TrackerDevice)d] = pose;
            }
            return frame;
        }
    }
}
