using NUnit.Framework;
using TemporalIK.Cli.Commands;
using TemporalIK.Tests.Fixtures;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// <c>temporalik bench</c> on the small fixture model: every figure is measured, and the bound paths allocate
    /// nothing.
    /// </summary>
    public class BenchCommandTests
    {
        [Test]
        public void MeasuresEveryFigureAndTheBoundPathsAllocateNothing()
        {
            var model = ModelFixtures.PathOf(ModelFixtures.HeadAligned);
            var r = BenchCommand.Run(model, steps: 1000, offlineTicks: 200, progress: false);
            Assert.That(r.StepP50Us, Is.GreaterThan(0));
            Assert.That(r.StepBytesPerStep, Is.EqualTo(0));
            Assert.That(r.FrameBytesPerStep, Is.EqualTo(0));
            Assert.That(r.DisplayFrameBytes, Is.EqualTo(0));
            Assert.That(r.ReferenceBytesPerStep, Is.GreaterThan(0), "the common path allocates tensors per call");
            Assert.That(r.ReferenceRatio, Is.GreaterThan(0));
            Assert.That(r.FrameP50Us, Is.GreaterThan(0));
            Assert.That(r.OfflineFramesPerSecond, Is.GreaterThan(0));
            Assert.That(r.RecordingFramesPerSecond, Is.GreaterThan(0));
            Assert.That(r.FeatureSet, Is.EqualTo("head-aligned"));
            Assert.That(r.PostP50Us, Is.GreaterThan(0));
            Assert.That(r.PostBytesPerFrame, Is.EqualTo(0), "post-processing allocates nothing per pose");
            Assert.That(r.PostGroundingContactsP50Us, Is.GreaterThan(0), "grounding with a model's contacts");
        }
    }
}
