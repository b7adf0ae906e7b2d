using System;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Tests.Features
{
    public class BodyProportionsTests
    {
        [TestCase(0.80f, 0.56f)]
        [TestCase(1.00f, 0.72f)]
        [TestCase(0.92f, 0.60f)]
        public void ASkeletonReshapedToProportions_HasThem_AtItsOwnHeadHeight(float armSpan, float hipHeight)
        {
            var skeleton = CanonicalTestMotion.Skeleton(1.7f);
            var shaped = new BodyProportions(armSpan, hipHeight).Apply(skeleton);
            var measured = BodyProportions.FromRestPose(shaped);
            Assert.That(measured.ArmSpan, Is.EqualTo(armSpan).Within(1e-4f));
            Assert.That(measured.HipHeight, Is.EqualTo(hipHeight).Within(1e-4f));
            Assert.That(BodySize.FromRestPose(shaped), Is.EqualTo(BodySize.FromRestPose(skeleton)).Within(1e-4f));
        }

        [Test]
        public void OnlyTheArmsLegsAndSpineChange_LeftAndRightAlike()
        {
            var skeleton = CanonicalTestMotion.Skeleton();
            var factors = new float[CanonicalSkeleton.JointCount];
            var own = BodyProportions.FromRestPose(skeleton);
            own.WithArmSpan(own.ArmSpan * 1.1f).Factors(skeleton, factors);
            for (int j = 0; j < factors.Length; j++)
                Assert.That(factors[j], Is.EqualTo(factors[CanonicalSkeleton.MirrorOf[j]]), $"joint {j}");
            Assert.That(factors[CanonicalSkeleton.LeftForeArm], Is.GreaterThan(1.05f), "the upper arm stretches");
            Assert.That(factors[CanonicalSkeleton.LeftShoulder], Is.EqualTo(1f), "the collarbone does not");
            Assert.That(factors[CanonicalSkeleton.LeftLeg], Is.EqualTo(1f).Within(1e-5f), "nor do the legs");
            Assert.That(factors[CanonicalSkeleton.Spine], Is.EqualTo(1f).Within(1e-5f), "nor the spine");
        }

        [Test]
        public void ImplausibleProportions_AreRefused_NamingTheRange()
        {
            Assert.That(() => new BodyProportions(0.2f, 0.6f),
                Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("0.5 to 1.5"));
            Assert.That(() => new BodyProportions(0.9f, float.NaN), Throws.TypeOf<ArgumentOutOfRangeException>());
        }

        [Test]
        public void AnUnknownProportion_IsZero_AndLeavesItsBonesAsTheyAre()
        {
            var skeleton = CanonicalTestMotion.Skeleton(1.7f);
            var own = BodyProportions.FromRestPose(skeleton);
            var armsOnly = new BodyProportions(own.ArmSpan * 1.1f, 0);
            Assert.That(armsOnly.KnowsArmSpan && !armsOnly.KnowsHipHeight, Is.True);
            var shaped = BodyProportions.FromRestPose(armsOnly.Apply(skeleton));
            Assert.That(shaped.HipHeight, Is.EqualTo(own.HipHeight).Within(1e-5f), "legs kept");
            Assert.That(shaped.ArmSpan, Is.EqualTo(own.ArmSpan * 1.1f).Within(1e-4f));
            var none = BodyProportions.FromRestPose(BodyProportions.Unknown.Apply(skeleton));
            Assert.That(none, Is.EqualTo(own), "nothing known, nothing changed");
            Assert.That(new HeadAlignedFeatureSet().Proportions, Is.EqualTo(BodyProportions.Unknown),
                "a stream tells the network nothing until calibration does");
        }
    }
}
