using System;
using System.Numerics;

namespace TemporalIK.Core.Kinematics
{
    /// <summary>
    /// Frames of local joint transforms for a <see cref="Skeleton"/>, in runtime space, sampled evenly.
    /// Frame f, joint j is at index <c>f * JointCount + j</c> of both arrays. A joint's local position is its
    /// rest offset unless the source animated it (the root always carries its position here).
    /// </summary>
    public sealed class SkeletalMotion
    {
        public SkeletalMotion(Skeleton skeleton, double frameRate, int frameCount, Vector3[] localPositions, Quaternion[] localRotations)
        {
            long n = (long)frameCount * skeleton.JointCount;
            if (localPositions.Length != n || localRotations.Length != n)
                throw new ArgumentException($"expected {frameCount} frames x {skeleton.JointCount} joints of positions and rotations");
            if (!(frameRate > 0))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "frame rate must be positive");
            Skeleton = skeleton;
            FrameRate = frameRate;
            FrameCount = frameCount;
            LocalPositions = localPositions;
            LocalRotations = localRotations;
        }

        public Skeleton Skeleton { get; }

        public double FrameRate { get; }

        public int FrameCount { get; }

        public double Duration => FrameCount / FrameRate;

        public Vector3[] LocalPositions { get; }

        public Quaternion[] LocalRotations { get; }

        public Span<Vector3> FramePositions(int frame) => new Span<Vector3>(LocalPositions, frame * Skeleton.JointCount, Skeleton.JointCount);

        public Span<Quaternion> FrameRotations(int frame) => new Span<Quaternion>(LocalRotations, frame * Skeleton.JointCount, Skeleton.JointCount);
    }
}
