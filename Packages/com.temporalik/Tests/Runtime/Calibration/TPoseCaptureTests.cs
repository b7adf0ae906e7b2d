using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tests.Calibration
{
    public class TPoseCaptureTests
    {
        static TrackerFrame Sample(double t, float jitter, Quaternion headRotation)
        {
            return new TrackerFrame
            {
                Time = t,
                Head = new TrackerPose(new Vector3(0, 1.7f + jitter, 0), headRotation),
                LeftHand = new TrackerPose(new Vector3(-0.8f, 1.45f, jitter), Quaternion.Identity),
                RightHand = new TrackerPose(new Vector3(0.8f, 1.45f, -jitter), Quaternion.Identity),
            };
        }

        [Test]
        public void ACompleteHoldAveragesTheSamples()
        {
            var capture = new TPoseCapture(duration: 1.0, tolerance: 0.03f);
            bool done = false;
            for (int i = 0; i <= 50 && !done; i++)
                done = capture.Add(Sample(i * 0.02, i % 2 == 0 ? 0.01f : -0.01f, Quaternion.Identity));
            Assert.That(done, Is.True);
            Assert.That(capture.Progress, Is.EqualTo(1f));
            var mean = capture.Average();
            Assert.That(mean.Head.Position.Y, Is.EqualTo(1.7f).Within(1e-3f));
            Assert.That(mean.LeftHand.Position.Z, Is.EqualTo(0f).Within(1e-3f));
            Assert.That(mean.Head.IsTracked, Is.True);
        }

        [Test]
        public void RotationsOfOppositeSignAverageToTheRotationTheyShare()
        {
            var q = Quaternion.CreateFromYawPitchRoll(0.4f, 0.1f, 0f);
            var negated = new Quaternion(-q.X, -q.Y, -q.Z, -q.W);
            var capture = new TPoseCapture(0.05);
            capture.Add(Sample(0.00, 0, q));
            capture.Add(Sample(0.03, 0, negated));
            capture.Add(Sample(0.06, 0, q));
            Assert.That(Math.Abs(Quaternion.Dot(capture.Average().Head.Rotation, q)), Is.EqualTo(1f).Within(1e-5f));
        }

        [Test]
        public void MovingStartsTheHoldOver()
        {
            var capture = new TPoseCapture(1.0, 0.03f);
            for (int i = 0; i < 30; i++) capture.Add(Sample(i * 0.02, 0, Quaternion.Identity));
            capture.Add(Sample(0.6, 0.1f, Quaternion.Identity));
            Assert.That(capture.Restarts, Is.EqualTo(1));
            Assert.That(capture.SampleCount, Is.EqualTo(1));
            Assert.That(capture.IsComplete, Is.False);
        }

        [Test]
        public void LosingADeviceStartsTheHoldOver()
        {
            var capture = new TPoseCapture(1.0);
            capture.Add(Sample(0, 0, Quaternion.Identity));
            var lost = Sample(0.02, 0, Quaternion.Identity);
            lost.Head.IsTracked = false;
            capture.Add(lost);
            Assert.That(capture.SampleCount, Is.EqualTo(0));
            Assert.That(() => capture.Average(), Throws.InvalidOperationException);
        }
    }
}
