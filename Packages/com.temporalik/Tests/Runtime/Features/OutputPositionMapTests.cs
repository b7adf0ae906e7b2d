using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tests.Features
{
    public class OutputPositionMapTests
    {
        [Test]
        public void OnASkeletonWithoutForwardOffsets_TheMapTimesTheTargetIsEveryJointsPositionInTheHeadingFrame()
        {
            var skeleton = Flattened(CanonicalTestMotion.Skeleton());
            double worst = WorstError(skeleton, out _);
            Assert.That(worst, Is.LessThan(1e-5), "body-size units");
        }

        [Test]
        public void ForwardOffsets_AreTheOnlyError_AndItIsBoundedByTheirLengthOnTheChain()
        {
            var skeleton = CanonicalTestMotion.Skeleton();
            float bodySize = BodySize.FromRestPose(skeleton);
            WorstError(skeleton, out var perJoint);
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
            {
                float bound = 0;
                for (int k = j; k > 0; k = CanonicalSkeleton.Parents[k]) bound += Math.Abs(skeleton.RestOffsets[k].Z);
                Assert.That(perJoint[j], Is.LessThanOrEqualTo(bound / bodySize + 1e-5), CanonicalSkeleton.JointNames[j]);
            }
            Assert.That(perJoint[CanonicalSkeleton.Hips], Is.LessThan(1e-6), "the hips are read directly");
            Assert.That(perJoint[CanonicalSkeleton.LeftToeBase], Is.GreaterThan(0), "the toe's forward offset is dropped");
        }

        [Test]
        public void TheMap_HasOneRowPerJointAxis_AndOneColumnPerOutput()
        {
            var layout = new HeadAlignedFeatureSet();
            var map = OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), 1.6f);
            Assert.That(map.Length, Is.EqualTo(OutputPositionMap.RowCount * layout.OutputSize));
            Assert.That(OutputPositionMap.RowCount, Is.EqualTo(63));
        }

        [Test]
        public void ThePaperLayout_HasNoMap_AndSaysWhy()
        {
            var paper = new PaperFeatureSet();
            Assert.That(OutputPositionMap.Supports(paper), Is.False);
            Assert.That(() => OutputPositionMap.Create(paper, CanonicalTestMotion.Skeleton(), 1.6f),
                Throws.ArgumentException.With.Message.Contains("no linear position map"));
        }

        [Test]
        public void ABodySizeThatIsNotAPositiveLength_IsRefused()
        {
            var layout = new HeadAlignedFeatureSet();
            Assert.That(() => OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), 0), Throws.InstanceOf<ArgumentOutOfRangeException>());
            Assert.That(() => OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), float.NaN), Throws.InstanceOf<ArgumentOutOfRangeException>());
        }

        // Largest distance over a moving, turning test motion between map · target and the true heading-frame position.
        static double WorstError(Skeleton skeleton, out double[] perJoint)
        {
            var motion = CanonicalTestMotion.Motion(skeleton, 80, seed: 5);
            var set = new HeadAlignedFeatureSet { BodySize = BodySize.FromRestPose(skeleton) };
            var map = OutputPositionMap.Create(set, skeleton, set.BodySize);
            var synthesizer = new TrackerSynthesizer();
            var pose = new CanonicalPose(skeleton);
            var input = new float[set.InputSize];
            var target = new float[set.OutputSize];
            perJoint = new double[CanonicalSkeleton.JointCount];
            double worst = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                set.EncodeInput(synthesizer.FromMotion(motion, f), input);
                pose.SetFromMotion(motion, f);
                set.EncodeTarget(pose, target);
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                {
                    var expected = set.Heading.PointToLocal(pose.GlobalPositions[j]) / set.BodySize;
                    var mapped = new Vector3(Row(map, 3 * j, target), Row(map, 3 * j + 1, target), Row(map, 3 * j + 2, target));
                    double error = (mapped - expected).Length();
                    perJoint[j] = Math.Max(perJoint[j], error);
                    worst = Math.Max(worst, error);
                }
            }
            return worst;
        }

        static float Row(float[] map, int row, float[] vector)
        {
            float sum = 0;
            for (int c = 0; c < vector.Length; c++) sum += map[row * vector.Length + c] * vector[c];
            return sum;
        }

        static Skeleton Flattened(Skeleton skeleton)
        {
            var offsets = new Vector3[skeleton.JointCount];
            for (int j = 0; j < offsets.Length; j++) offsets[j] = skeleton.RestOffsets[j] * new Vector3(1, 1, 0);
            return new Skeleton(skeleton.JointNames, skeleton.Parents, offsets);
        }
    }
}
