using System;
using System.Numerics;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// A body's proportions beside its size: the arm span (the distance between the wrists in a T-pose) and the hip
    /// height (the hips joint above the floor standing), each as a fraction of the standing head height
    /// (<see cref="BodySize"/>). Two people of one height differ in both; the three devices show the arm span in a
    /// T-pose but not the legs, so the hip height is usually unknown. Either may be 0, unknown: a model is told so
    /// (it was trained with some of each unknown) and infers what it can from the motion. For mocap both come from the
    /// rest pose.
    /// </summary>
    public readonly struct BodyProportions : IEquatable<BodyProportions>
    {
        /// <summary>Narrowest and widest arm span, as a fraction of head height, that a body may have.</summary>
        public const float MinArmSpan = 0.5f, MaxArmSpan = 1.5f;

        /// <summary>Lowest and highest hip height, as a fraction of head height, that a body may have.</summary>
        public const float MinHipHeight = 0.3f, MaxHipHeight = 0.8f;

        /// <summary>
        /// Proportions of <paramref name="armSpan"/> and <paramref name="hipHeight"/> head heights, each 0 where not
        /// known.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">A ratio is neither 0 nor in its plausible range.</exception>
        public BodyProportions(float armSpan, float hipHeight)
        {
            if (!(armSpan == 0 || (armSpan >= MinArmSpan && armSpan <= MaxArmSpan)))
                throw new ArgumentOutOfRangeException(nameof(armSpan), armSpan,
                    $"the arm span must be 0 (unknown) or {MinArmSpan} to {MaxArmSpan} head heights");
            if (!(hipHeight == 0 || (hipHeight >= MinHipHeight && hipHeight <= MaxHipHeight)))
                throw new ArgumentOutOfRangeException(nameof(hipHeight), hipHeight,
                    $"the hip height must be 0 (unknown) or {MinHipHeight} to {MaxHipHeight} head heights");
            ArmSpan = armSpan;
            HipHeight = hipHeight;
        }

        /// <summary>Neither proportion known (the default value).</summary>
        public static BodyProportions Unknown => default;

        /// <summary>Wrist-to-wrist distance in a T-pose over the standing head height; 0 where not known.</summary>
        public float ArmSpan { get; }

        /// <summary>Height of the hips joint above the floor, standing, over the standing head height; 0 where not
        /// known.</summary>
        public float HipHeight { get; }

        /// <summary>Whether the arm span is known.</summary>
        public bool KnowsArmSpan => ArmSpan > 0;

        /// <summary>Whether the hip height is known.</summary>
        public bool KnowsHipHeight => HipHeight > 0;

        /// <summary>Whether neither proportion is known.</summary>
        public bool IsUnknown => !KnowsArmSpan && !KnowsHipHeight;

        /// <summary>These proportions with another arm span (head heights; 0: unknown).</summary>
        public BodyProportions WithArmSpan(float armSpan) => new BodyProportions(armSpan, HipHeight);

        /// <summary>These proportions with another hip height (head heights; 0: unknown).</summary>
        public BodyProportions WithHipHeight(float hipHeight) => new BodyProportions(ArmSpan, hipHeight);

        /// <summary>
        /// The proportions of a canonical skeleton's rest pose (a T-pose): the wrists' distance and the hips' height
        /// above the lowest joint, over <see cref="BodySize.FromRestPose"/>.
        /// </summary>
        public static BodyProportions FromRestPose(Skeleton skeleton)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            RequireCanonical(skeleton);
            Span<Vector3> positions = stackalloc Vector3[CanonicalSkeleton.JointCount];
            Span<Quaternion> rotations = stackalloc Quaternion[CanonicalSkeleton.JointCount];
            ForwardKinematics.ComputeRest(skeleton, positions, rotations);
            float lowest = Lowest(positions);
            float height = positions[CanonicalSkeleton.Head].Y - lowest;
            if (!(height > 0.01f))
                throw new ArgumentException("the skeleton's rest pose has no upright head, so it has no proportions");
            float span = Vector3.Distance(positions[CanonicalSkeleton.LeftHand],
                positions[CanonicalSkeleton.RightHand]);
            return new BodyProportions(span / height, (positions[CanonicalSkeleton.Hips].Y - lowest) / height);
        }

        /// <summary>
        /// Per-joint factors for the rest offsets of <paramref name="skeleton"/> (a canonical skeleton, rest pose a
        /// T-pose) that give it these proportions at its own head height: the upper arms and forearms of both sides
        /// stretch alike to the arm span, the thighs and shins to the hip height, and the spine, neck and head take
        /// up the difference so the head height stays. Other joints keep factor 1, and so do the arms or the legs where
        /// their proportion is unknown.
        /// </summary>
        public void Factors(Skeleton skeleton, Span<float> factors)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            RequireCanonical(skeleton);
            if (factors.Length < CanonicalSkeleton.JointCount)
                throw new ArgumentException($"expected {CanonicalSkeleton.JointCount} factors", nameof(factors));
            Span<Vector3> positions = stackalloc Vector3[CanonicalSkeleton.JointCount];
            Span<Quaternion> rotations = stackalloc Quaternion[CanonicalSkeleton.JointCount];
            ForwardKinematics.ComputeRest(skeleton, positions, rotations);
            float lowest = Lowest(positions);
            float height = positions[CanonicalSkeleton.Head].Y - lowest;
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++) factors[j] = 1;
            var offsets = skeleton.RestOffsets;

            if (KnowsArmSpan)
            {
                // Arms: each wrist moves along its two bones, linearly in their factor k; solve |u + k v| = span.
                var arms = offsets[CanonicalSkeleton.LeftForeArm] + offsets[CanonicalSkeleton.LeftHand];
                var armsRight = offsets[CanonicalSkeleton.RightForeArm] + offsets[CanonicalSkeleton.RightHand];
                var v = arms - armsRight;
                var u = positions[CanonicalSkeleton.LeftHand] - positions[CanonicalSkeleton.RightHand] - v;
                float span = ArmSpan * height;
                float a = v.LengthSquared(), b = 2 * Vector3.Dot(u, v), c = u.LengthSquared() - span * span;
                float discriminant = b * b - 4 * a * c;
                if (!(a > 1e-12f) || discriminant < 0)
                    throw new ArgumentException(
                        $"no arm length gives this skeleton an arm span of {ArmSpan:0.###} head heights");
                float arm = (-b + MathF.Sqrt(discriminant)) / (2 * a);
                if (!(arm > 0))
                    throw new ArgumentException(
                        $"the skeleton's shoulders are wider than an arm span of {ArmSpan:0.###}");
                factors[CanonicalSkeleton.LeftForeArm] = factors[CanonicalSkeleton.LeftHand] = arm;
                factors[CanonicalSkeleton.RightForeArm] = factors[CanonicalSkeleton.RightHand] = arm;
            }
            if (!KnowsHipHeight) return;

            // Legs: the hips stand on the longer leg; its thigh and shin drop the hips by their length's y.
            float thighShin = -Math.Min(
                offsets[CanonicalSkeleton.LeftLeg].Y + offsets[CanonicalSkeleton.LeftFoot].Y,
                offsets[CanonicalSkeleton.RightLeg].Y + offsets[CanonicalSkeleton.RightFoot].Y);
            float hips = positions[CanonicalSkeleton.Hips].Y - lowest;
            float leg = thighShin > 1e-6f ? 1 + (HipHeight * height - hips) / thighShin : 1;
            if (!(leg > 0))
                throw new ArgumentException($"no leg length gives this skeleton a hip height of {HipHeight:0.###}");
            factors[CanonicalSkeleton.LeftLeg] = factors[CanonicalSkeleton.LeftFoot] = leg;
            factors[CanonicalSkeleton.RightLeg] = factors[CanonicalSkeleton.RightFoot] = leg;

            // Torso: the head keeps its height above the new hips.
            float torso = positions[CanonicalSkeleton.Head].Y - positions[CanonicalSkeleton.Hips].Y;
            float torsoFactor = (height - HipHeight * height) / torso;
            if (!(torsoFactor > 0))
                throw new ArgumentException($"a hip height of {HipHeight:0.###} leaves this skeleton no torso");
            factors[CanonicalSkeleton.Spine] = factors[CanonicalSkeleton.Spine1] = torsoFactor;
            factors[CanonicalSkeleton.Neck] = factors[CanonicalSkeleton.Head] = torsoFactor;
        }

        /// <summary>
        /// <paramref name="skeleton"/> (canonical, T-pose rest) with these proportions at its own head height, its
        /// root raised or lowered so the lowest joint stays where it was.
        /// </summary>
        public Skeleton Apply(Skeleton skeleton)
        {
            Span<float> factors = stackalloc float[CanonicalSkeleton.JointCount];
            Factors(skeleton, factors);
            var offsets = new Vector3[CanonicalSkeleton.JointCount];
            for (int j = 0; j < offsets.Length; j++) offsets[j] = skeleton.RestOffsets[j] * factors[j];
            // The root offset is a position: move it by the change of the hips' height above the lowest joint.
            Span<Vector3> before = stackalloc Vector3[CanonicalSkeleton.JointCount];
            Span<Vector3> after = stackalloc Vector3[CanonicalSkeleton.JointCount];
            Span<Quaternion> rotations = stackalloc Quaternion[CanonicalSkeleton.JointCount];
            ForwardKinematics.ComputeRest(skeleton, before, rotations);
            var shaped = new Skeleton(skeleton.JointNames, skeleton.Parents, offsets);
            ForwardKinematics.ComputeRest(shaped, after, rotations);
            offsets[0].Y += Lowest(before) - Lowest(after);
            return new Skeleton(skeleton.JointNames, skeleton.Parents, offsets);
        }

        /// <inheritdoc/>
        public bool Equals(BodyProportions other) => ArmSpan == other.ArmSpan && HipHeight == other.HipHeight;

        /// <inheritdoc/>
        public override bool Equals(object obj) => obj is BodyProportions other && Equals(other);

        /// <inheritdoc/>
        public override int GetHashCode() => (ArmSpan.GetHashCode() * 397) ^ HipHeight.GetHashCode();

        /// <summary>Whether two proportions are the same.</summary>
        public static bool operator ==(BodyProportions a, BodyProportions b) => a.Equals(b);

        /// <summary>Whether two proportions differ.</summary>
        public static bool operator !=(BodyProportions a, BodyProportions b) => !a.Equals(b);

        /// <inheritdoc/>
        public override string ToString() =>
            $"arm span {(KnowsArmSpan ? ArmSpan.ToString("0.###") : "unknown")}, hip height " +
            $"{(KnowsHipHeight ? HipHeight.ToString("0.###") : "unknown")} (head heights)";

        static float Lowest(ReadOnlySpan<Vector3> positions)
        {
            float lowest = float.MaxValue;
            foreach (var p in positions) lowest = Math.Min(lowest, p.Y);
            return lowest;
        }

        static void RequireCanonical(Skeleton skeleton)
        {
            if (skeleton.JointCount != CanonicalSkeleton.JointCount)
                throw new ArgumentException(
                    $"expected the {CanonicalSkeleton.JointCount}-joint canonical skeleton, found " +
                    $"{skeleton.JointCount} joints");
        }
    }
}
