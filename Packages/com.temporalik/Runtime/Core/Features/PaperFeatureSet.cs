using System;
using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// The report's configuration, <c>paper</c>, kept as a baseline: world positions in metres and Euler angles
    /// as sin/cos, nothing normalised, nothing relative (invariance comes only from augmentation).
    /// <para>Inputs (27): per device world position (3) and world rotation as Euler sin/cos (6).</para>
    /// <para>Outputs (129): root position in the world (3), then per canonical joint its local rotation as Euler
    /// sin/cos (6).</para> Euler angles use Unity's order, R = Ry * Rx * Rz (Z applied first), written sin x, cos x,
    /// sin y, cos y, sin z, cos z.
    /// </summary>
    public sealed class PaperFeatureSet : IFeatureSet
    {
        /// <summary>The configuration's name in metadata.</summary>
        public const string FeatureName = "paper";

        /// <summary>Layout version; bump it when the meaning of any column changes.</summary>
        public const int Version = 1;

        /// <summary>Length of an input vector.</summary>
        public const int InputCount = 27;
        /// <summary>Length of an output vector: root position (3) and Euler sin/cos (6) per canonical joint.</summary>
        public const int OutputCount = 3 + 6 * CanonicalSkeleton.JointCount;

        const RotationOrder k_Order = RotationOrder.YXZ;
        const float k_DegToRad = MathF.PI / 180f;
        const float k_RadToDeg = 180f / MathF.PI;

        static readonly FeatureField[] s_Inputs =
        {
            new FeatureField("head.position", 0, 3, "position", "world"),
            new FeatureField("head.rotation", 3, 6, "sincos", "world"),
            new FeatureField("leftHand.position", 9, 3, "position", "world"),
            new FeatureField("leftHand.rotation", 12, 6, "sincos", "world"),
            new FeatureField("rightHand.position", 18, 3, "position", "world"),
            new FeatureField("rightHand.rotation", 21, 6, "sincos", "world"),
        };

        static readonly FeatureField[] s_Outputs = BuildOutputs();
        static readonly int[] s_WorldXZInput = { 0, 2, 9, 11, 18, 20 };
        static readonly int[] s_WorldXZOutput = { 0, 2 };

        readonly DeviceHold m_Hold = new DeviceHold();
        float m_BodySize = 1;

        /// <inheritdoc/>
        public string Name => FeatureName;

        /// <inheritdoc/>
        public int InputSize => InputCount;

        /// <inheritdoc/>
        public int OutputSize => OutputCount;

        /// <inheritdoc/>
        public IReadOnlyList<FeatureField> Inputs => s_Inputs;

        /// <inheritdoc/>
        public IReadOnlyList<FeatureField> Outputs => s_Outputs;

        /// <summary>Not used to normalise (the report does not); held lost devices start at this height.</summary>
        public float BodySize
        {
            get => m_BodySize;
            set
            {
                if (!(value > 0) || float.IsInfinity(value))
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        "body size must be a positive length in metres");
                m_BodySize = value;
            }
        }

        /// <summary>Bit (1 &lt;&lt; device) for each device held at its last good pose in the last tick.</summary>
        public int HeldDevices => m_Hold.HeldMask;

        /// <inheritdoc/>
        public void Reset() => m_Hold.Reset();

        /// <inheritdoc/>
        public void EncodeInput(in TrackerFrame frame, Span<float> input)
        {
            if (input.Length < InputCount)
                throw new ArgumentException($"the input vector needs {InputCount} entries", nameof(input));
            m_Hold.Apply(frame, m_BodySize, out var head, out var left, out var right);
            EncodeDevice(head, input, 0);
            EncodeDevice(left, input, 9);
            EncodeDevice(right, input, 18);
        }

        /// <inheritdoc/>
        public void EncodeTarget(CanonicalPose pose, Span<float> target)
        {
            if (target.Length < OutputCount)
                throw new ArgumentException($"the target vector needs {OutputCount} entries", nameof(target));
            var root = pose.GlobalPositions[CanonicalSkeleton.Hips];
            target[0] = root.X;
            target[1] = root.Y;
            target[2] = root.Z;
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                WriteEuler(pose.LocalRotations[j], target.Slice(3 + 6 * j, 6));
        }

        /// <inheritdoc/>
        public void DecodeOutput(ReadOnlySpan<float> output, CanonicalPose pose)
        {
            if (output.Length < OutputCount)
                throw new ArgumentException($"the output vector needs {OutputCount} entries", nameof(output));
            pose.RootPosition = new Vector3(output[0], output[1], output[2]);
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                pose.LocalRotations[j] = ReadEuler(output.Slice(3 + 6 * j, 6));
            pose.ComputeGlobals();
        }

        /// <inheritdoc/>
        public BodyProportions Proportions { get; set; }

        /// <inheritdoc/>
        public bool HasContacts => false;

        /// <inheritdoc/>
        public void DecodeContacts(ReadOnlySpan<float> output, out FootContacts contacts) => contacts = default;

        /// <inheritdoc/>
        public JsonValue Describe() =>
            FeatureLayout.Describe(this, Version, FeatureLayout.LengthsInMetres, s_WorldXZInput, s_WorldXZOutput)
            .Set("sincos",
                "Euler angles in Unity's order, R = Ry * Rx * Rz (Z applied first): sin x, cos x, sin y, cos y, sin " +
                "z, cos z");

        static void EncodeDevice(in TrackerPose pose, Span<float> input, int offset)
        {
            input[offset] = pose.Position.X;
            input[offset + 1] = pose.Position.Y;
            input[offset + 2] = pose.Position.Z;
            WriteEuler(pose.Rotation, input.Slice(offset + 3, 6));
        }

        static void WriteEuler(Quaternion rotation, Span<float> destination)
        {
            var degrees = EulerAngles.FromQuaternion(rotation, k_Order);
            WriteAngle(degrees.X * k_DegToRad, destination, 0);
            WriteAngle(degrees.Y * k_DegToRad, destination, 2);
            WriteAngle(degrees.Z * k_DegToRad, destination, 4);
        }

        static void WriteAngle(float radians, Span<float> destination, int offset)
        {
            destination[offset] = MathF.Sin(radians);
            destination[offset + 1] = MathF.Cos(radians);
        }

        static Quaternion ReadEuler(ReadOnlySpan<float> source)
        {
            var degrees = new Vector3(
                MathF.Atan2(source[0], source[1]) * k_RadToDeg,
                MathF.Atan2(source[2], source[3]) * k_RadToDeg,
                MathF.Atan2(source[4], source[5]) * k_RadToDeg);
            return EulerAngles.ToQuaternion(degrees, k_Order);
        }

        static FeatureField[] BuildOutputs()
        {
            var fields = new FeatureField[1 + CanonicalSkeleton.JointCount];
            fields[0] = new FeatureField("Hips.position", 0, 3, "position", "world");
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                fields[1 + j] = new FeatureField(CanonicalSkeleton.JointNames[j] + ".rotation", 3 + 6 * j, 6, "sincos",
                    "local");
            return fields;
        }
    }
}
