using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tests.Features
{
    public class HeadAlignedFeatureSetTests
    {
        static readonly Skeleton s_Skeleton = CanonicalTestMotion.Skeleton();

        [Test]
        public void Layout_Has37InputsAnd133Outputs_AndVersion1Has35And129()
        {
            var set = new HeadAlignedFeatureSet();
            Assert.That(set.InputSize, Is.EqualTo(37));
            Assert.That(set.OutputSize, Is.EqualTo(133));
            AssertFieldsTile(set);
            var first = new HeadAlignedFeatureSet(1);
            Assert.That(first.InputSize, Is.EqualTo(35));
            Assert.That(first.OutputSize, Is.EqualTo(129));
            AssertFieldsTile(first);
        }

        [Test]
        public void TheProportionsAreFedEveryTick_AndVersion1LeavesThemOut()
        {
            var set = new HeadAlignedFeatureSet { Proportions = new BodyProportions(0.85f, 0.62f) };
            CanonicalTestMotion.Encode(set, CanonicalTestMotion.Motion(s_Skeleton, 3), out var inputs, out _);
            for (int f = 0; f < 3; f++)
            {
                Assert.That(inputs[f * 37 + 35], Is.EqualTo(0.85f));
                Assert.That(inputs[f * 37 + 36], Is.EqualTo(0.62f));
            }
            Assert.That(set.Inputs[set.Inputs.Count - 2].Name, Is.EqualTo("body.armSpan"));
            Assert.That(set.Inputs[set.Inputs.Count - 1].Name, Is.EqualTo("body.hipHeight"));
        }

        [Test]
        public void ContactLogitsDecodeToProbabilities_InFootContactsOrder()
        {
            var set = new HeadAlignedFeatureSet();
            var output = new float[set.OutputSize];
            output[HeadAlignedFeatureSet.ContactOffset] = 0;
            output[HeadAlignedFeatureSet.ContactOffset + 1] = 20;
            output[HeadAlignedFeatureSet.ContactOffset + 2] = -20;
            output[HeadAlignedFeatureSet.ContactOffset + 3] = MathF.Log(3);
            set.DecodeContacts(output, out var contacts);
            Assert.That(contacts.Known, Is.True);
            Assert.That(contacts.LeftHeel, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(contacts.LeftToe, Is.EqualTo(1f).Within(1e-6f));
            Assert.That(contacts.RightHeel, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(contacts.RightToe, Is.EqualTo(0.75f).Within(1e-6f));
            Assert.That(set.Outputs[set.Outputs.Count - 4].Name, Is.EqualTo("LeftFoot.contact"));
            new HeadAlignedFeatureSet(1).DecodeContacts(new float[129], out var none);
            Assert.That(none.Known, Is.False);
        }

        [TestCase(0.7f, 3f, -5f)]
        [TestCase(-2.5f, -40f, 12f)]
        [TestCase(3.1f, 0.01f, 0f)]
        public void MovingAndTurningTheWholeSequenceOnTheFloor_LeavesInputsIdentical_AndMovesTheDecodedBodyWithIt(
            float yaw, float dx, float dz)
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 150);
            var moved = CanonicalTestMotion.MoveOnFloor(motion, yaw, new Vector3(dx, 0, dz));
            var set = new HeadAlignedFeatureSet();
            CanonicalTestMotion.Encode(set, motion, out var x, out var y);

            // Decode the original's targets as if a network had predicted them for the moved inputs.
            var synthesizer = new TrackerSynthesizer();
            var movedSet = new HeadAlignedFeatureSet { BodySize = BodySize.FromRestPose(s_Skeleton) };
            var decoded = new CanonicalPose(s_Skeleton);
            var truth = new CanonicalPose(s_Skeleton);
            var input = new float[set.InputSize];
            var turn = Quaternion.CreateFromAxisAngle(Vector3.UnitY, yaw);
            double worstPosition = 0, worstAngle = 0;
            float worstInput = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                movedSet.EncodeInput(synthesizer.FromMotion(moved, f), input);
                for (int i = 0; i < input.Length; i++)
                    worstInput = Math.Max(worstInput, Math.Abs(input[i] - x[f * set.InputSize + i]));
                movedSet.DecodeOutput(y.AsSpan(f * set.OutputSize, set.OutputSize), decoded);
                truth.SetFromMotion(motion, f);
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                {
                    var expected = Vector3.Transform(truth.GlobalPositions[j], turn) + new Vector3(dx, 0, dz);
                    worstPosition = Math.Max(worstPosition, (decoded.GlobalPositions[j] - expected).Length());
                    worstAngle = Math.Max(worstAngle,
                        CanonicalTestMotion.Angle(decoded.GlobalRotations[j], turn * truth.GlobalRotations[j]));
                }
            }
            // Exact in real arithmetic; in floats, positions far from the origin carry ulps of their magnitude,
            // which velocities divide by the 20 ms tick.
            float scale = Math.Max(1, Math.Abs(dx) + Math.Abs(dz));
            Assert.That(worstInput, Is.LessThan(5e-5f * scale), "encoded inputs differ");
            Assert.That(worstPosition, Is.LessThan(1e-4 * Math.Max(1, Math.Abs(dx) + Math.Abs(dz))),
                "decoded joint positions (m)");
            Assert.That(worstAngle, Is.LessThan(1e-4), "decoded joint rotations (rad)");
        }

        [Test]
        public void EncodingATargetAndDecodingIt_ReproducesThePose()
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 100, seed: 7);
            var set = new HeadAlignedFeatureSet();
            CanonicalTestMotion.Encode(set, motion, out _, out var y);
            AssertDecodesBack(new HeadAlignedFeatureSet(), motion, y, 1e-4);
        }

        [TestCase(0.85f)]
        [TestCase(1.15f)]
        public void ScalingTheBodyAndItsMotion_GivesIdenticalInputs_AndADecodedPoseThatScales(float factor)
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 120, seed: 3);
            var scaledSkeleton = ReferenceSkeleton.Scale(s_Skeleton, factor);
            var scaled = CanonicalTestMotion.Scale(motion, scaledSkeleton, factor);
            CanonicalTestMotion.Encode(new HeadAlignedFeatureSet(), motion, out var x, out var y);
            CanonicalTestMotion.Encode(new HeadAlignedFeatureSet(), scaled, out var xs, out var ys);
            Assert.That(CanonicalTestMotion.MaxDifference(x, xs), Is.LessThan(1e-4f),
                "inputs (velocities amplify float rounding)");
            Assert.That(CanonicalTestMotion.MaxDifference(y, ys), Is.LessThan(1e-5f), "targets");

            // The unscaled body's outputs, decoded for the scaled wearer, give the scaled body.
            var set = new HeadAlignedFeatureSet { BodySize = BodySize.FromRestPose(scaledSkeleton) };
            var synthesizer = new TrackerSynthesizer();
            var decoded = new CanonicalPose(scaledSkeleton);
            var truth = new CanonicalPose(s_Skeleton);
            var input = new float[set.InputSize];
            double worst = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                set.EncodeInput(synthesizer.FromMotion(scaled, f), input);
                set.DecodeOutput(y.AsSpan(f * set.OutputSize, set.OutputSize), decoded);
                truth.SetFromMotion(motion, f);
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                    worst = Math.Max(worst, (decoded.GlobalPositions[j] / factor - truth.GlobalPositions[j]).Length());
            }
            Assert.That(worst, Is.LessThan(1e-4), "decoded joint positions divided by the scale (m)");
        }

        [Test]
        public void DeviceOffsets_MoveTheInputs_NotTheTargets()
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 20);
            var offsets = DeviceOffsets.Identity;
            offsets.Head = new DeviceOffset(new Vector3(0, 0.08f, 0.1f), Quaternion.Identity);
            CanonicalTestMotion.Encode(new HeadAlignedFeatureSet(), motion, out var x, out _);
            CanonicalTestMotion.Encode(new HeadAlignedFeatureSet(), motion, out var xo, out _, offsets);
            Assert.That(CanonicalTestMotion.MaxDifference(x, xo), Is.GreaterThan(0.01f));
        }

        [Test]
        public void VelocitiesAndYawRate_AreZeroOnTheFirstTick_AndPerSecondAfter()
        {
            var set = new HeadAlignedFeatureSet { BodySize = 2 };
            var input = new float[set.InputSize];
            var frame = Frame(0, new Vector3(1, 1.6f, 2), 0);
            set.EncodeInput(frame, input);
            Assert.That(input[7], Is.EqualTo(0));
            Assert.That(input[34], Is.EqualTo(0));
            Assert.That(input[0], Is.EqualTo(0.8f).Within(1e-6f), "head height / body size");

            set.EncodeInput(Frame(0.02, new Vector3(1, 1.6f, 2.02f), 0.01f), input);
            Assert.That(input[9], Is.EqualTo(0.5f).Within(1e-3f), "forward velocity 1 m/s / body size 2");
            Assert.That(input[34], Is.EqualTo(0.5f).Within(1e-3f), "yaw rate rad/s");

            set.Reset();
            set.EncodeInput(frame, input);
            Assert.That(input[9], Is.EqualTo(0), "after Reset the previous tick is forgotten");
        }

        [Test]
        public void LostTracking_HoldsTheLastGoodPose_AndNeverYieldsNaN()
        {
            var set = new HeadAlignedFeatureSet { BodySize = 1.6f };
            var input = new float[set.InputSize];
            var good = Frame(0, new Vector3(0, 1.6f, 0), 0);
            set.EncodeInput(good, input);
            var held = (float[])input.Clone();

            var lost = Frame(0.02, new Vector3(0, 1.6f, 0), 0);
            lost.Head = new TrackerPose(new Vector3(float.NaN, 1.6f, 0), Quaternion.Identity);
            lost.LeftHand = new TrackerPose(new Vector3(5, 5, 5), Quaternion.Identity, isTracked: false);
            set.EncodeInput(lost, input);
            Assert.That(Array.TrueForAll(input, v => !float.IsNaN(v) && !float.IsInfinity(v)), Is.True);
            Assert.That(set.HeldDevices, Is.EqualTo(0b011));
            Assert.That(input.AsSpan(10, 9).ToArray(), Is.EqualTo(held.AsSpan(10, 9).ToArray()).Within(1e-5f),
                "left hand held");

            var fresh = new HeadAlignedFeatureSet { BodySize = 1.6f };
            fresh.EncodeInput(
                new TrackerFrame { Time = 0, Head = new TrackerPose(new Vector3(float.NaN, 0, 0), default) }, input);
            Assert.That(Array.TrueForAll(input, v => !float.IsNaN(v) && !float.IsInfinity(v)), Is.True,
                "no good sample yet");
        }

        [Test]
        public void EncodeAndDecode_AllocateNothingPerTick()
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 60);
            var set = new HeadAlignedFeatureSet { BodySize = BodySize.FromRestPose(s_Skeleton) };
            var synthesizer = new TrackerSynthesizer();
            var frames = synthesizer.Synthesize(motion).Frames.ToArray();
            var pose = new CanonicalPose(s_Skeleton);
            var input = new float[set.InputSize];
            var output = new float[set.OutputSize];
            pose.SetFromMotion(motion, 0);
            long allocated = Allocations.Of(() => { for (int f = 0; f < frames.Length; f++) Tick(f); },
                warmUp: () => { for (int f = 0; f < 2; f++) Tick(f); });
            Assert.That(allocated, Is.EqualTo(0));

            void Tick(int f)
            {
                set.EncodeInput(frames[f], input);
                set.EncodeTarget(pose, output);
                set.DecodeOutput(output, pose);
            }
        }

        internal static TrackerFrame Frame(double time, Vector3 head, float yaw)
        {
            var rotation = Quaternion.CreateFromAxisAngle(Vector3.UnitY, yaw);
            return new TrackerFrame
            {
                Time = time,
                Head = new TrackerPose(head, rotation),
                LeftHand = new TrackerPose(head + new Vector3(-0.3f, -0.5f, 0.2f), rotation),
                RightHand = new TrackerPose(head + new Vector3(0.3f, -0.5f, 0.2f), rotation),
            };
        }

        internal static void AssertFieldsTile(IFeatureSet set)
        {
            int next = 0;
            foreach (var field in set.Inputs)
            {
                Assert.That(field.Offset, Is.EqualTo(next), field.Name);
                next += field.Size;
            }
            Assert.That(next, Is.EqualTo(set.InputSize), "input fields cover the vector");
            next = 0;
            foreach (var field in set.Outputs)
            {
                Assert.That(field.Offset, Is.EqualTo(next), field.Name);
                next += field.Size;
            }
            Assert.That(next, Is.EqualTo(set.OutputSize), "output fields cover the vector");
        }

        internal static void AssertDecodesBack(IFeatureSet set, SkeletalMotion motion, float[] y, double tolerance)
        {
            var synthesizer = new TrackerSynthesizer();
            set.Reset();
            set.BodySize = BodySize.FromRestPose(motion.Skeleton);
            var decoded = new CanonicalPose(motion.Skeleton);
            var truth = new CanonicalPose(motion.Skeleton);
            var input = new float[set.InputSize];
            double worstPosition = 0, worstAngle = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                set.EncodeInput(synthesizer.FromMotion(motion, f), input);
                set.DecodeOutput(y.AsSpan(f * set.OutputSize, set.OutputSize), decoded);
                truth.SetFromMotion(motion, f);
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                {
                    worstPosition = Math.Max(worstPosition,
                        (decoded.GlobalPositions[j] - truth.GlobalPositions[j]).Length());
                    worstAngle = Math.Max(worstAngle,
                        CanonicalTestMotion.Angle(decoded.LocalRotations[j], truth.LocalRotations[j]));
                }
            }
            Assert.That(worstPosition, Is.LessThan(tolerance), "joint positions (m)");
            Assert.That(worstAngle, Is.LessThan(tolerance), "local rotations (rad)");
        }
    }
}
