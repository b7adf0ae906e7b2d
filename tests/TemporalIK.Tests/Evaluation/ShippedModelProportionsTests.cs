using System;
using System.IO;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tools.Datasets;

namespace TemporalIK.Tests.Evaluation
{
    /// <summary>
    /// The shipped default model knows a wearer's arm span (issue 24): one motion played by a long-armed and a
    /// short-armed body of the same height, each calibrated with its own arm span, has each body's hands on its own
    /// controllers straight out of the network, before any post-processing.
    /// </summary>
    public class ShippedModelProportionsTests
    {
        const float k_ShortArms = 0.84f, k_LongArms = 0.98f;
        const double k_WarmUpSeconds = 2;

        [TestCase("skl_s05_a05_r01.bvh")] // waving with both hands: the arms reach out and up
        [TestCase("skl_s07_a04_r01.bvh")] // punching: the arms straighten forward
        public void LongAndShortArmsOfOneHeight_EachPutTheHandsOnTheirOwnDevices_BeforePostProcessing(string take)
        {
            var path = Path.Combine(TestData.RequireData("mhad-val"), take);
            var model = TestData.PackageFile("Runtime/Models/temporalik-default.onnx");
            using var predictor = PosePredictor.Load(model);
            if (!predictor.Metadata.TakesProportions)
                Assert.Inconclusive("the shipped default model does not take body proportions");
            var motion = MotionResampler.Resample(CanonicalMotionLoader.Load(path), predictor.FrameRate);

            var shortBody = Reshaped(motion, k_ShortArms);
            var longBody = Reshaped(motion, k_LongArms);
            var shortArms = Reach(predictor, shortBody, true, out var shortDevices);
            var longArms = Reach(predictor, longBody, true, out var longDevices);
            // The same bodies without a T-pose: the network is given the typical arm span.
            var shortUntold = Reach(predictor, shortBody, false, out _);
            var longUntold = Reach(predictor, longBody, false, out _);
            TestContext.Progress.WriteLine($"{take}: hands from their devices, told / not told the arm span: short " +
                $"arms {shortArms * 100:0.00} / {shortUntold * 100:0.00} cm, long arms {longArms * 100:0.00} / " +
                $"{longUntold * 100:0.00} cm");

            Assert.Multiple(() =>
            {
                Assert.That(longDevices - shortDevices, Is.GreaterThan(0.05f),
                    "the two bodies' wrists should be apart by more than the tolerance, or the test proves nothing");
                Assert.That(shortArms, Is.LessThan(0.03f), "mean hand-to-device distance, short arms (m)");
                Assert.That(longArms, Is.LessThan(0.03f), "mean hand-to-device distance, long arms (m)");
                Assert.That(shortArms + longArms, Is.LessThan(shortUntold + longUntold),
                    "told the arm span, the hands land nearer their devices than when it is not told");
            });
        }

        // The take on its own skeleton reshaped to an arm span (head heights), same head and hip height.
        static SkeletalMotion Reshaped(SkeletalMotion motion, float armSpan)
        {
            var own = BodyProportions.FromRestPose(motion.Skeleton);
            var factors = new float[CanonicalSkeleton.JointCount];
            own.WithArmSpan(armSpan).Factors(motion.Skeleton, factors);
            return MotionEdits.Reshape(motion, 0, 1, factors);
        }

        // Mean distance (m) of the network's hands from the body's own wrists after the warm-up, stepped as at run
        // time with the body's T-pose calibration, the network's pose put on the body's own skeleton (its global
        // rotations from its hips, as eval scores it); devices: the mean distance of the wrists from the head, so the
        // two bodies can be told apart.
        static float Reach(PosePredictor predictor, SkeletalMotion motion, bool tellArmSpan, out float devices)
        {
            float size = BodySize.FromRestPose(motion.Skeleton);
            float span = tellArmSpan ? BodyProportions.FromRestPose(motion.Skeleton).ArmSpan * size : 0;
            predictor.Calibration = new BodyCalibration(DeviceOffset.Identity, DeviceOffset.Identity,
                DeviceOffset.Identity, size, span);
            predictor.Reset();
            var recording = new TrackerSynthesizer().Synthesize(motion);
            var own = new CanonicalPose(motion.Skeleton);
            double sum = 0, reach = 0;
            int count = 0;
            for (int f = 0; f < recording.Frames.Count; f++)
            {
                var frame = recording.Frames[f];
                predictor.Step(frame);
                if (frame.Time < k_WarmUpSeconds) continue;
                Array.Copy(predictor.Pose.GlobalRotations, own.GlobalRotations, CanonicalSkeleton.JointCount);
                own.SetFromGlobalRotations(predictor.Pose.GlobalPositions[CanonicalSkeleton.Hips]);
                var pose = own.GlobalPositions;
                sum += Vector3.Distance(pose[CanonicalSkeleton.LeftHand], frame.LeftHand.Position)
                    + Vector3.Distance(pose[CanonicalSkeleton.RightHand], frame.RightHand.Position);
                reach += Vector3.Distance(frame.Head.Position, frame.LeftHand.Position)
                    + Vector3.Distance(frame.Head.Position, frame.RightHand.Position);
                count += 2;
            }
            devices = (float)(reach / Math.Max(1, count));
            return (float)(sum / Math.Max(1, count));
        }
    }
}
