using System;
using System.Collections.Generic;
using System.Numerics;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// The default configuration, <c>head-aligned</c>: everything in the heading frame of the head (see
    /// <see cref="Heading"/>), lengths divided by body size, rotations as 6D, velocities per second. It is
    /// invariant by construction to where the wearer stands and faces, and to their size.
    /// <para>Inputs (37): head height (1), head rotation (6), head velocity (3); per hand position (3),
    /// rotation (6), velocity (3); the heading's yaw rate in rad/s (1); the body's proportions, arm span and hip
    /// height in head heights, the typical body's (<see cref="TypicalProportions"/>) where not known (2, see
    /// <see cref="BodyProportions"/>).</para>
    /// <para>Outputs (133): hips position (3), then the global rotation of each of the 21 canonical joints (6
    /// each), then a contact logit for each foot joint (4: left ankle and toe, right ankle and toe; see
    /// <see cref="FootContacts"/>).</para>
    /// <para>Version 1, which models up to 0.5.0 use, has neither the proportions nor the contacts (35 inputs, 129
    /// outputs); <see cref="HeadAlignedFeatureSet(int)"/> builds it.</para>
    /// </summary>
    public sealed class HeadAlignedFeatureSet : IFeatureSet
    {
        /// <summary>The configuration's name in metadata.</summary>
        public const string FeatureName = "head-aligned";

        /// <summary>Layout version this runtime writes; bump it when the meaning of any column changes.</summary>
        public const int Version = 2;

        /// <summary>The first version, without body proportions and contacts, which this runtime still reads.</summary>
        public const int FirstVersion = 1;

        /// <summary>Length of an input vector (this version).</summary>
        public const int InputCount = 37;

        /// <summary>
        /// Length of an output vector (this version): hips position (3), a 6D rotation per canonical joint, and the
        /// foot contact logits.
        /// </summary>
        public const int OutputCount = 3 + 6 * CanonicalSkeleton.JointCount + FootContacts.Count;

        /// <summary>Lengths of version 1's vectors: no proportions, no contacts.</summary>
        public const int FirstVersionInputCount = 35, FirstVersionOutputCount = 3 + 6 * CanonicalSkeleton.JointCount;

        /// <summary>First column of the contact logits in the output (version 2 on).</summary>
        public const int ContactOffset = FirstVersionOutputCount;

        /// <summary>Proportions of the mean training body (models' reference skeletons are near it).</summary>
        public static readonly BodyProportions TypicalProportions = new BodyProportions(0.916f, 0.604f);
        /// <summary>The canonical joints of the contact outputs, in order (the order of <see cref="FootContacts"/>).
        /// </summary>
        public static readonly IReadOnlyList<int> ContactJoints = new[]
        {
            CanonicalSkeleton.LeftFoot, CanonicalSkeleton.LeftToeBase,
            CanonicalSkeleton.RightFoot, CanonicalSkeleton.RightToeBase,
        };

        // Below this time step (seconds) two ticks are treated as one: velocities would be noise.
        const double k_MinTimeStep = 1e-6;

        static readonly FeatureField[] s_Inputs =
        {
            new FeatureField("head.height", 0, 1, "height", "heading"),
            new FeatureField("head.rotation", 1, 6, "rotation6d", "heading"),
            new FeatureField("head.velocity", 7, 3, "velocity", "heading"),
            new FeatureField("leftHand.position", 10, 3, "position", "heading"),
            new FeatureField("leftHand.rotation", 13, 6, "rotation6d", "heading"),
            new FeatureField("leftHand.velocity", 19, 3, "velocity", "heading"),
            new FeatureField("rightHand.position", 22, 3, "position", "heading"),
            new FeatureField("rightHand.rotation", 25, 6, "rotation6d", "heading"),
            new FeatureField("rightHand.velocity", 31, 3, "velocity", "heading"),
            new FeatureField("heading.yawRate", 34, 1, "yawRate", "world"),
            new FeatureField("body.armSpan", 35, 1, "proportion", "body"),
            new FeatureField("body.hipHeight", 36, 1, "proportion", "body"),
        };

        // Version 1 ends before the body.* fields.
        static readonly FeatureField[] s_FirstVersionInputs = s_Inputs.AsSpan(0, s_Inputs.Length - 2).ToArray();
        static readonly FeatureField[] s_Outputs = BuildOutputs(true);
        static readonly FeatureField[] s_FirstVersionOutputs = BuildOutputs(false);

        readonly int m_Version;
        readonly FeatureField[] m_Inputs, m_Outputs;

        readonly DeviceHold m_Hold = new DeviceHold();
        float m_BodySize = 1;
        bool m_HasPrevious;
        double m_PreviousTime;
        float m_PreviousYaw;
        Vector3 m_PreviousHead, m_PreviousLeft, m_PreviousRight;
        Heading m_Heading = new Heading(Vector3.Zero, 0);

        /// <summary>The layout of this runtime's version (<see cref="Version"/>).</summary>
        public HeadAlignedFeatureSet() : this(Version)
        {
        }

        /// <summary>
        /// The layout of <paramref name="version"/>, <see cref="FirstVersion"/> to <see cref="Version"/>.
        /// </summary>
        public HeadAlignedFeatureSet(int version)
        {
            if (version < FirstVersion || version > Version)
                throw new ArgumentOutOfRangeException(nameof(version), version,
                    $"feature layout \"{FeatureName}\" has versions {FirstVersion} to {Version}");
            m_Version = version;
            m_Inputs = version >= 2 ? s_Inputs : s_FirstVersionInputs;
            m_Outputs = version >= 2 ? s_Outputs : s_FirstVersionOutputs;
        }

        /// <inheritdoc/>
        public string Name => FeatureName;

        /// <summary>The layout version this instance encodes.</summary>
        public int LayoutVersion => m_Version;

        /// <inheritdoc/>
        public int InputSize => m_Version >= 2 ? InputCount : FirstVersionInputCount;

        /// <inheritdoc/>
        public int OutputSize => m_Version >= 2 ? OutputCount : FirstVersionOutputCount;

        /// <inheritdoc/>
        public IReadOnlyList<FeatureField> Inputs => m_Inputs;

        /// <inheritdoc/>
        public IReadOnlyList<FeatureField> Outputs => m_Outputs;

        /// <inheritdoc/>
        public bool HasContacts => m_Version >= 2;

        /// <inheritdoc/>
        public BodyProportions Proportions { get; set; }

        /// <inheritdoc/>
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

        /// <summary>The heading frame of the last encoded tick.</summary>
        public Heading Heading => m_Heading;

        /// <summary>Bit (1 &lt;&lt; device) for each device held at its last good pose in the last tick.</summary>
        public int HeldDevices => m_Hold.HeldMask;

        /// <inheritdoc/>
        public void Reset()
        {
            m_HasPrevious = false;
            m_Hold.Reset();
            m_Heading = new Heading(Vector3.Zero, 0);
        }

        /// <inheritdoc/>
        public void EncodeInput(in TrackerFrame frame, Span<float> input)
        {
            if (input.Length < InputSize)
                throw new ArgumentException($"the input vector needs {InputSize} entries", nameof(input));
            m_Hold.Apply(frame, m_BodySize, out var head, out var left, out var right);
            var heading = Heading.FromHead(head.Position, head.Rotation, m_HasPrevious ? m_PreviousYaw : 0);
            double dt = frame.Time - m_PreviousTime;
            bool moving = m_HasPrevious && dt > k_MinTimeStep && !double.IsInfinity(dt);
            float velocityScale = moving ? (float)(1.0 / (dt * m_BodySize)) : 0;
            float lengthScale = 1 / m_BodySize;

            input[0] = head.Position.Y * lengthScale;
            Rotation6D.Write(heading.RotationToLocal(head.Rotation), input.Slice(1, 6));
            WriteVector(heading.DirectionToLocal(head.Position - m_PreviousHead) * velocityScale, input, 7);
            EncodeHand(heading, left, m_PreviousLeft, lengthScale, velocityScale, input, 10);
            EncodeHand(heading, right, m_PreviousRight, lengthScale, velocityScale, input, 22);
            input[34] = moving ? (float)(Heading.WrapAngle(heading.Yaw - m_PreviousYaw) / dt) : 0;
            if (m_Version >= 2)
            {
                // An unknown proportion is fed as the typical training body's: measured on people no training folder
                // holds, that beat a network trained to be told "unknown" (model card, 0.6.0).
                var body = Proportions;
                input[35] = body.KnowsArmSpan ? body.ArmSpan : TypicalProportions.ArmSpan;
                input[36] = body.KnowsHipHeight ? body.HipHeight : TypicalProportions.HipHeight;
            }

            m_Heading = heading;
            m_HasPrevious = true;
            m_PreviousTime = frame.Time;
            m_PreviousYaw = heading.Yaw;
            m_PreviousHead = head.Position;
            m_PreviousLeft = left.Position;
            m_PreviousRight = right.Position;
        }

        /// <inheritdoc/>
        public void EncodeTarget(CanonicalPose pose, Span<float> target)
        {
            if (target.Length < OutputSize)
                throw new ArgumentException($"the target vector needs {OutputSize} entries", nameof(target));
            WriteVector(m_Heading.PointToLocal(pose.GlobalPositions[CanonicalSkeleton.Hips]) / m_BodySize, target, 0);
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                Rotation6D.Write(m_Heading.RotationToLocal(pose.GlobalRotations[j]), target.Slice(3 + 6 * j, 6));
            // Contact is a property of the motion around this tick, not of one pose: the data set builder labels it.
            if (m_Version >= 2) target.Slice(ContactOffset, FootContacts.Count).Clear();
        }

        /// <inheritdoc/>
        public void DecodeOutput(ReadOnlySpan<float> output, CanonicalPose pose)
        {
            if (output.Length < OutputSize)
                throw new ArgumentException($"the output vector needs {OutputSize} entries", nameof(output));
            var hips = m_Heading.PointToWorld(new Vector3(output[0], output[1], output[2]) * m_BodySize);
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                pose.GlobalRotations[j] = m_Heading.RotationToWorld(Rotation6D.Read(output.Slice(3 + 6 * j, 6)));
            pose.SetFromGlobalRotations(hips);
        }

        /// <inheritdoc/>
        public void DecodeContacts(ReadOnlySpan<float> output, out FootContacts contacts)
        {
            contacts = default;
            if (m_Version < 2) return;
            if (output.Length < OutputSize)
                throw new ArgumentException($"the output vector needs {OutputSize} entries", nameof(output));
            for (int i = 0; i < FootContacts.Count; i++) contacts[i] = Logistic(output[ContactOffset + i]);
            contacts.Known = true;
        }

        static float Logistic(float logit) => logit >= 0 ? 1 / (1 + MathF.Exp(-logit))
            : MathF.Exp(logit) / (1 + MathF.Exp(logit));

        /// <inheritdoc/>
        public JsonValue Describe() =>
            FeatureLayout.Describe(this, m_Version, FeatureLayout.LengthsInBodySize, Array.Empty<int>(),
                Array.Empty<int>())
            .Set("heading",
                "origin: the head device on the floor (x, 0, z); +Z: its facing on the floor, forward - up * forward.y")
            .Set("rotation6d", FeatureLayout.Rotation6DNote);

        static void EncodeHand(in Heading heading, in TrackerPose hand, Vector3 previous, float lengthScale,
            float velocityScale, Span<float> input, int offset)
        {
            WriteVector(heading.PointToLocal(hand.Position) * lengthScale, input, offset);
            Rotation6D.Write(heading.RotationToLocal(hand.Rotation), input.Slice(offset + 3, 6));
            WriteVector(heading.DirectionToLocal(hand.Position - previous) * velocityScale, input, offset + 9);
        }

        static void WriteVector(Vector3 v, Span<float> destination, int offset)
        {
            destination[offset] = v.X;
            destination[offset + 1] = v.Y;
            destination[offset + 2] = v.Z;
        }

        static FeatureField[] BuildOutputs(bool contacts)
        {
            var fields = new List<FeatureField>(1 + CanonicalSkeleton.JointCount + FootContacts.Count)
            {
                new FeatureField("Hips.position", 0, 3, "position", "heading"),
            };
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                fields.Add(new FeatureField(CanonicalSkeleton.JointNames[j] + ".rotation", 3 + 6 * j, 6,
                    "rotation6d", "heading"));
            if (contacts)
                for (int i = 0; i < FootContacts.Count; i++)
                    fields.Add(new FeatureField(CanonicalSkeleton.JointNames[ContactJoints[i]] + ".contact",
                        ContactOffset + i, 1, "contactLogit", "none"));
            return fields.ToArray();
        }

    }
}
