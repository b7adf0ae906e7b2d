using System;
using System.IO;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tests.Inference
{
    /// <summary>
    /// What the shipped model promises, checked end to end (tracker input → ONNX Runtime → pose) on the package's
    /// sample CMU walk: the predicted body scales with the wearer, and moves and turns with them on the floor. For each
    /// of the package's models: the default (2 x 192) and the fast one for crowds (2 x 128).
    /// </summary>
    [TestFixture("temporalik-default.onnx")]
    [TestFixture("temporalik-fast.onnx")]
    public class ShippedModelTests
    {
        readonly string m_File;

        public ShippedModelTests(string file) => m_File = file;

        string ModelPath => TestData.PackageFile("Runtime/Models/" + m_File);

        static SkeletalMotion Walk() =>
            MotionResampler.Resample(
                CanonicalMotionLoader.Load(TestData.PackageFile("Samples~/Mocap Playback/walk.bvh")), 50);

        /// <summary>Global joint positions of every tick predicted from the motion's synthesised trackers.</summary>
        Vector3[][] Predict(SkeletalMotion motion)
        {
            using var predictor = PosePredictor.Load(ModelPath);
            predictor.BodySize = BodySize.FromRestPose(motion.Skeleton);
            var recording = new TrackerSynthesizer().Synthesize(motion);
            var result = new Vector3[recording.Count][];
            for (int f = 0; f < recording.Count; f++)
            {
                predictor.Step(recording.Frames[f]);
                result[f] = (Vector3[])predictor.Pose.GlobalPositions.Clone();
            }
            return result;
        }

        static SkeletalMotion Scaled(SkeletalMotion m, float s)
        {
            var offsets = new Vector3[m.Skeleton.JointCount];
            for (int j = 0; j < offsets.Length; j++) offsets[j] = m.Skeleton.RestOffsets[j] * s;
            var skeleton = new Skeleton(m.Skeleton.JointNames, m.Skeleton.Parents, offsets);
            var positions = new Vector3[m.LocalPositions.Length];
            for (int i = 0; i < positions.Length; i++) positions[i] = m.LocalPositions[i] * s;
            return new SkeletalMotion(skeleton, m.FrameRate, m.FrameCount, positions,
                (Quaternion[])m.LocalRotations.Clone());
        }

        /// <summary>
        /// The whole take turned about +Y by <paramref name="turn"/> and moved by <paramref name="move"/> on the floor.
        /// </summary>
        static SkeletalMotion Moved(SkeletalMotion m, Quaternion turn, Vector3 move)
        {
            var positions = (Vector3[])m.LocalPositions.Clone();
            var rotations = (Quaternion[])m.LocalRotations.Clone();
            int n = m.Skeleton.JointCount;
            for (int f = 0; f < m.FrameCount; f++)
            {
                positions[f * n] = Vector3.Transform(positions[f * n], turn) + move;
                rotations[f * n] = Quaternion.Normalize(turn * rotations[f * n]);
            }
            return new SkeletalMotion(m.Skeleton, m.FrameRate, m.FrameCount, positions, rotations);
        }

        [TestCase(0.85f)]
        [TestCase(1.15f)]
        public void ThePredictedBodyScalesWithTheWearer(float scale)
        {
            var walk = Walk();
            var reference = Predict(walk);
            var scaled = Predict(Scaled(walk, scale));

            double worst = 0;
            for (int f = 0; f < reference.Length; f++)
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                    worst = Math.Max(worst, Vector3.Distance(scaled[f][j] / scale, reference[f][j]));
            TestContext.Out.WriteLine(
                $"scale {scale}: worst joint distance after dividing out the scale {worst * 100:F3} cm");
            Assert.That(worst, Is.LessThan(0.02),
                "joint positions within 2 cm of the scaled prediction, after dividing out the scale");
        }

        [Test]
        public void ThePredictionMovesAndTurnsWithTheWearerOnTheFloor()
        {
            var walk = Walk();
            var turn = Quaternion.CreateFromAxisAngle(Vector3.UnitY, 2.1f);
            var move = new Vector3(3.5f, 0, -7.25f);
            var reference = Predict(walk);
            var moved = Predict(Moved(walk, turn, move));

            double worst = 0;
            for (int f = 0; f < reference.Length; f++)
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                    worst = Math.Max(worst,
                        Vector3.Distance(moved[f][j], Vector3.Transform(reference[f][j], turn) + move));
            TestContext.Out.WriteLine(
                $"worst joint distance from the moved and turned prediction {worst * 1000:F3} mm");
            Assert.That(worst, Is.LessThan(0.002),
                "the same body, moved and turned with the input (2 mm: float rounding of world coordinates)");
        }

        [Test]
        public void TheShippedModelDescribesItself()
        {
            using var predictor = PosePredictor.Load(ModelPath);
            var m = predictor.Metadata;
            Assert.That(m.FeatureName, Is.EqualTo("head-aligned"));
            Assert.That(m.FrameRate, Is.EqualTo(50));
            Assert.That(m.ReferenceSkeleton.JointCount, Is.EqualTo(CanonicalSkeleton.JointCount));
            Assert.That(m.License, Does.Contain("CMU").Or.Contain("mocap.cs.cmu.edu"));
            // Its measured validation figures travel with it (written by training/annotate.py from `temporalik eval`):
            // both folders, with sane values (MODEL_CARD.md has the exact ones).
            // The default was chosen on people no training folder holds (mhad-val), so it carries that folder too.
            var folders = m_File == "temporalik-default.onnx"
                ? new[] { "cmu-val", "accad-val", "mhad-val" }
                : new[] { "cmu-val", "accad-val" };
            foreach (var folder in folders)
            {
                var figures = m.Json["metrics"][folder];
                Assert.That(figures["frames"].AsInt(), Is.GreaterThan(5000), folder);
                // Plausible, not good: cmu-val's raw figure for 0.6.0 is 16.5 cm, because CMU's converted bodies carry
                // their hips at 0.69 of the head height and the network, not told it, assumes the typical 0.60
                // (MODEL_CARD.md: 8.5 cm told, 8.0 with post-processing).
                Assert.That(figures["meanJointPositionErrorCm"].AsDouble(), Is.InRange(1.0, 20.0), folder);
                Assert.That(figures["lowerBodyPositionErrorCm"].AsDouble(), Is.InRange(1.0, 25.0), folder);
            }
            // The package stays small: every model travels in every user's build.
            Assert.That(new FileInfo(ModelPath).Length, Is.LessThan(2_500_000));
        }
    }
}
