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
        public void TheMapTimesTheExtendedTarget_IsEveryJointsPositionInTheHeadingFrame()
        {
            double worst = WorstError(CanonicalTestMotion.Skeleton(), perturb: false);
            Assert.That(worst, Is.LessThan(1e-5), "body-size units");
        }

        [Test]
        public void OnAnOutputThatIsNoExactRotation_TheMapGivesThePositionsTheDecodeGives()
        {
            // What a loss scores: a network's 6D columns are neither unit nor orthogonal; Extend decodes them as the
            // runtime does.
            double worst = WorstError(CanonicalTestMotion.Skeleton(), perturb: true);
            Assert.That(worst, Is.LessThan(1e-5), "body-size units");
        }

        [Test]
        public void TheMap_HasOneRowPerJointAxis_AndOneColumnPerOutput()
        {
            var layout = new HeadAlignedFeatureSet();
            var map = OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), 1.6f);
            Assert.That(OutputPositionMap.RowCount, Is.EqualTo(63));
            Assert.That(OutputPositionMap.ExtendedSize(layout), Is.EqualTo(133 + 63),
                "the outputs, then each joint's third rotation column");
            Assert.That(map.Length, Is.EqualTo(63 * 196));
        }

        [Test]
        public void ThePaperLayout_HasNoMap_AndSaysWhy()
        {
            var paper = new PaperFeatureSet();
            Assert.That(OutputPositionMap.Supports(paper), Is.False);
            Assert.That(() => OutputPositionMap.Create(paper, CanonicalTestMotion.Skeleton(), 1.6f),
                Throws.ArgumentException.With.Message.Contains("no position map"));
        }

        [Test]
        public void ABodySizeThatIsNotAPositiveLength_IsRefused()
        {
            var layout = new HeadAlignedFeatureSet();
            Assert.That(() => OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), 0),
                Throws.InstanceOf<ArgumentOutOfRangeException>());
            Assert.That(() => OutputPositionMap.Create(layout, CanonicalTestMotion.Skeleton(), float.NaN),
                Throws.InstanceOf<ArgumentOutOfRangeException>());
        }

        // Largest distance over a moving, turning test motion between map . extended output and the heading-frame
        // position of each joint, for the targets themselves or for perturbed targets and the pose they decode to.
        static double WorstError(Skeleton skeleton, bool perturb)
        {
            var motion = CanonicalTestMotion.Motion(skeleton, 80, seed: 5);
            var set = new HeadAlignedFeatureSet { BodySize = BodySize.FromRestPose(skeleton) };
            var map = OutputPositionMap.Create(set, skeleton, set.BodySize);
            var synthesizer = new TrackerSynthesizer();
            var pose = new CanonicalPose(skeleton);
            var decoded = new CanonicalPose(skeleton);
            var input = new float[set.InputSize];
            var output = new float[set.OutputSize];
            var extended = new float[OutputPositionMap.ExtendedSize(set)];
            var random = new Random(11);
            double worst = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                set.EncodeInput(synthesizer.FromMotion(motion, f), input);
                pose.SetFromMotion(motion, f);
                set.EncodeTarget(pose, output);
                if (perturb)
                {
                    for (int i = 0; i < output.Length; i++)
                        output[i] = output[i] * (0.7f + 0.6f * (float)random.NextDouble()) + 0.1f
                            * (float)(random.NextDouble() - 0.5);
                    set.DecodeOutput(output, decoded);
                }
                var truth = perturb ? decoded : pose;
                OutputPositionMap.Extend(set, output, extended);
                for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
                {
                    var expected = set.Heading.PointToLocal(truth.GlobalPositions[j]) / set.BodySize;
                    var mapped = new Vector3(Row(map, 3 * j, extended), Row(map, 3 * j + 1, extended),
                        Row(map, 3 * j + 2, extended));
                    worst = Math.Max(worst, (mapped - expected).Length());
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
    }
}
