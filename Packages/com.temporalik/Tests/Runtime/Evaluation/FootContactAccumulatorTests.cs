using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Tests.Evaluation
{
    /// <summary>
    /// Foot contact figures against the mocap's labels, as <c>temporalik eval</c> reports them: precision, recall,
    /// contact duration and skating while the truth is in contact.
    /// </summary>
    public class FootContactAccumulatorTests
    {
        const double Rate = 50;
        static readonly Vector3[] s_Still = new Vector3[CanonicalSkeleton.JointCount];

        static float[] Labels(bool left, bool right) => new[]
        {
            left ? 1f : 0f, left ? 1f : 0f, right ? 1f : 0f, right ? 1f : 0f,
        };

        static FootContacts Predicted(bool left, bool right) => new FootContacts
        {
            LeftHeel = left ? 0.9f : 0.1f, LeftToe = 0.1f, RightHeel = right ? 0.9f : 0.1f, RightToe = 0.1f,
            Known = true,
        };

        [Test]
        public void PrecisionAndRecallCountFeetAgainstTheLabels()
        {
            // Left: truly planted on frames 0-5, said planted on frames 2-7; right: never planted, never said so.
            var acc = new FootContactAccumulator(Rate);
            for (int f = 0; f < 10; f++)
                acc.Add(s_Still, s_Still, Labels(f <= 5, false), Predicted(f >= 2 && f <= 7, false));
            var s = acc.Summarize();
            Assert.That(s.Precision, Is.EqualTo(4.0 / 6).Within(1e-12), "frames 2-5 of the six said planted");
            Assert.That(s.Recall, Is.EqualTo(4.0 / 6).Within(1e-12), "frames 2-5 of the six truly planted");
            Assert.That(s.TrueContactFraction, Is.EqualTo(6.0 / 20).Within(1e-12));
            Assert.That(s.PredictedContactFraction, Is.EqualTo(6.0 / 20).Within(1e-12));
            Assert.That(s.KnownFrameCount, Is.EqualTo(10));
        }

        [Test]
        public void AFootIsInContactWhenItsHeelOrToeIs()
        {
            var acc = new FootContactAccumulator(Rate);
            // Only the left toe labelled; only the left toe's probability high.
            var contacts = new FootContacts { LeftToe = 0.8f, Known = true };
            acc.Add(s_Still, s_Still, new[] { 0f, 1f, 0f, 0f }, contacts);
            var s = acc.Summarize();
            Assert.That(s.Precision, Is.EqualTo(1));
            Assert.That(s.Recall, Is.EqualTo(1));
        }

        [Test]
        public void ContactDurationIsTheMeanLengthOfTheEstimatorsContacts()
        {
            // Left: a 5-frame contact, a gap, a 15-frame contact cut by the end of the motion; then a new motion whose
            // 10-frame contact is not joined to it.
            var acc = new FootContactAccumulator(Rate);
            for (int f = 0; f < 25; f++)
                acc.Add(s_Still, s_Still, Labels(true, false), Predicted(f < 5 || f >= 10, false));
            acc.EndMotion();
            for (int f = 0; f < 10; f++) acc.Add(s_Still, s_Still, Labels(true, false), Predicted(true, false));
            var s = acc.Summarize();
            Assert.That(s.ContactCount, Is.EqualTo(3));
            Assert.That(s.MeanContactSeconds, Is.EqualTo((5 + 15 + 10) / 3.0 / Rate).Within(1e-12),
                "the open contact counts too");
        }

        [Test]
        public void SkatingCountsOnlyTheFramesTheTruthIsInContact()
        {
            // The predicted feet move 30 cm/s over the floor (and 1 m/s up, which does not count), the true ones
            // 5 cm/s; the truth is in contact on frames 10-19 only, and the predicted feet fly faster outside them.
            var acc = new FootContactAccumulator(Rate);
            var predicted = new Vector3[CanonicalSkeleton.JointCount];
            var truth = new Vector3[CanonicalSkeleton.JointCount];
            for (int f = 0; f < 30; f++)
            {
                bool contact = f >= 10 && f < 20;
                for (int j = 0; j < predicted.Length; j++)
                {
                    predicted[j] = new Vector3((contact ? 0.3f : 3f) * (float)(f / Rate), (float)(f / Rate), 0);
                    truth[j] = new Vector3(0, 0, 0.05f * (float)(f / Rate));
                }
                acc.Add(predicted, truth, Labels(contact, contact), default);
            }
            var s = acc.Summarize();
            // Frame 10's step comes from frame 9, outside the contact, so it is faster; frames 11-19 step at 30 cm/s.
            double first = 100 * Rate * Vector3.Distance(new Vector3(3f * 9 / 50f, 0, 0),
                new Vector3(0.3f * 10 / 50f, 0, 0));
            double expected = (first + 9 * 30) / 10;
            Assert.That(s.SkatingCmPerS, Is.EqualTo(expected).Within(1e-3));
            Assert.That(s.SkatingTruthCmPerS, Is.EqualTo(5).Within(1e-3));
            Assert.That(s.SkatingRatio, Is.EqualTo(expected / 5).Within(1e-3));
        }

        [Test]
        public void AnEstimatorWithoutContactsHasNoContactFigures()
        {
            var acc = new FootContactAccumulator(Rate);
            for (int f = 0; f < 5; f++) acc.Add(s_Still, s_Still, Labels(true, true), default);
            var s = acc.Summarize();
            Assert.That(s.Precision, Is.Null);
            Assert.That(s.Recall, Is.Null);
            Assert.That(s.MeanContactSeconds, Is.Null);
            Assert.That(s.PredictedContactFraction, Is.Null);
            Assert.That(s.ContactCount, Is.EqualTo(0));
            Assert.That(s.TrueContactFraction, Is.EqualTo(1));
        }

        [Test]
        public void AddingAFrameAllocatesNothing()
        {
            var acc = new FootContactAccumulator(Rate);
            var labels = Labels(true, false);
            var contacts = Predicted(true, true);
            void Run()
            {
                for (int f = 0; f < 100; f++) acc.Add(s_Still, s_Still, labels, contacts);
            }
            Assert.That(Allocations.Of(Run), Is.EqualTo(0));
        }
    }
}
