using System;
using System.IO;
using System.Numerics;
using TemporalIK.Core.Acclaim;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// A mocap take as alignment reads it: the file as written, its canonical motion, and the global pose of the
    /// Head, LeftHand and RightHand joints at every frame. The take's clock: file frame i is at i · frame time, so
    /// canonical frame f (after a synthetic first frame the rig drops) is at (f + <see cref="FirstFrame"/>) / rate.
    /// </summary>
    public sealed class MocapTake
    {
        readonly Vector3[] m_Positions;
        readonly Quaternion[] m_Rotations;

        MocapTake(string path, BvhDocument document, RigProfile rig, SkeletalMotion motion)
        {
            Path = path;
            Document = document;
            Rig = rig;
            Motion = motion;
            FirstFrame = rig.DropFirstFrame ? 1 : 0;
            int frames = motion.FrameCount;
            m_Positions = new Vector3[frames * 3];
            m_Rotations = new Quaternion[frames * 3];
            var positions = new Vector3[motion.Skeleton.JointCount];
            var rotations = new Quaternion[motion.Skeleton.JointCount];
            int[] joints = { CanonicalSkeleton.Head, CanonicalSkeleton.LeftHand, CanonicalSkeleton.RightHand };
            for (int f = 0; f < frames; f++)
            {
                ForwardKinematics.Compute(motion, f, positions, rotations);
                for (int d = 0; d < 3; d++)
                {
                    m_Positions[f * 3 + d] = positions[joints[d]];
                    m_Rotations[f * 3 + d] = rotations[joints[d]];
                }
            }
        }

        /// <summary>
        /// Reads a take (.bvh, or .amc with its .asf) and retargets it. A missing file, an unknown rig or a take of
        /// fewer than two frames is an error naming the file.
        /// </summary>
        public static MocapTake Load(string path)
        {
            if (!File.Exists(path)) throw new FileNotFoundException($"{path}: no such mocap take", path);
            var document = MocapFiles.Read(path);
            var motion = CanonicalMotionLoader.Load(document, out var rig);
            if (motion.FrameCount < 2)
                throw new InvalidDataException($"{path}: {motion.FrameCount} frame(s) of motion; a take to align to " +
                                               "needs at least two");
            return new MocapTake(path, document, rig, motion);
        }

        /// <summary>A take from a document already read (its source name names it in messages).</summary>
        public static MocapTake FromDocument(BvhDocument document)
        {
            var motion = CanonicalMotionLoader.Load(document, out var rig);
            if (motion.FrameCount < 2)
                throw new InvalidDataException($"{document.SourceName}: {motion.FrameCount} frame(s) of motion; a " +
                                               "take to align to needs at least two");
            return new MocapTake(document.SourceName, document, rig, motion);
        }

        /// <summary>The file read.</summary>
        public string Path { get; }

        /// <summary>The file as written.</summary>
        public BvhDocument Document { get; }

        /// <summary>The rig it was recognised as.</summary>
        public RigProfile Rig { get; }

        /// <summary>The canonical motion (runtime space, metres).</summary>
        public SkeletalMotion Motion { get; }

        /// <summary>File frame of canonical frame 0 (1 when the rig drops a synthetic first frame).</summary>
        public int FirstFrame { get; }

        /// <summary>Frames per second.</summary>
        public double FrameRate => Motion.FrameRate;

        /// <summary>Canonical frames.</summary>
        public int FrameCount => Motion.FrameCount;

        /// <summary>Take time of canonical frame <paramref name="frame"/>, seconds.</summary>
        public double TimeOf(int frame) => (frame + FirstFrame) / FrameRate;

        /// <summary>Global position of the joint <paramref name="device"/> stands for, at a canonical frame.</summary>
        public Vector3 JointPosition(TrackerDevice device, int frame) => m_Positions[frame * 3 + (int)device];

        /// <summary>Global rotation of the joint <paramref name="device"/> stands for, at a canonical frame.</summary>
        public Quaternion JointRotation(TrackerDevice device, int frame) => m_Rotations[frame * 3 + (int)device];
    }
}
