using System.IO;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Serialization;
using TemporalIK.Inference;
using TemporalIK.Tests.Fixtures;
using InferenceSession = Microsoft.ML.OnnxRuntime.InferenceSession;

namespace TemporalIK.Tests.Inference
{
    public class ModelDescriptionTests
    {
        static ModelDescription Read(string fixture)
        {
            using var options = LstmSession.CreateSessionOptions();
            using var session = new InferenceSession(ModelFixtures.Bytes(fixture), options);
            return ModelDescription.Read(session, fixture);
        }

        static void AssertRefused(string fixture, params string[] phrases)
        {
            var e = Assert.Throws<ModelException>(() => Read(fixture));
            Assert.That(e.Message, Does.StartWith($"model '{fixture}': "));
            Assert.That(e.ModelName, Is.EqualTo(fixture));
            foreach (var phrase in phrases) Assert.That(e.Message, Does.Contain(phrase));
        }

        [Test]
        public void AValidModelDescribesItself()
        {
            var meta = Read(ModelFixtures.HeadAligned);
            Assert.That(meta.FormatVersion, Is.EqualTo(1));
            Assert.That(meta.FrameRate, Is.EqualTo(50));
            Assert.That(meta.FeatureName, Is.EqualTo("head-aligned"));
            Assert.That(meta.InputSize, Is.EqualTo(35));
            Assert.That(meta.OutputSize, Is.EqualTo(129));
            Assert.That(meta.Layers, Is.EqualTo(2));
            Assert.That(meta.Hidden, Is.EqualTo(8));
            Assert.That(meta.ReferenceBodySize, Is.EqualTo(1.6f));
            Assert.That(meta.ReferenceSkeleton.JointNames, Is.EqualTo(CanonicalSkeleton.JointNames));
            Assert.That(BodySize.FromRestPose(meta.ReferenceSkeleton), Is.EqualTo(1f).Within(1e-4),
                "reference skeleton at body size 1");
            Assert.That(meta.License, Is.EqualTo("MIT"));
            Assert.That(meta.CreateFeatureSet().Name, Is.EqualTo("head-aligned"));
        }

        [Test]
        public void ThePaperBaselineIsHonouredToo()
        {
            var meta = Read(ModelFixtures.Paper);
            Assert.That(meta.FeatureName, Is.EqualTo("paper"));
            Assert.That(meta.InputSize, Is.EqualTo(27));
        }

        [Test]
        public void TheFixturesLayoutsAreWhatTheFeatureSetsDescribe([Values("paper", "head-aligned")] string name)
        {
            // make_fixtures.py builds the models from these files; they must not drift from the C# encoders.
            var file = JsonValue.Parse(File.ReadAllText(ModelFixtures.PathOf(name + ".layout.json")));
            // The head-aligned fixture keeps version 1, so the fixture models also prove older models still run.
            var set = name == "head-aligned" ? new HeadAlignedFeatureSet(file["version"].AsInt())
                : FeatureSetFactory.Create(name);
            Assert.That(file.ToJson(false), Is.EqualTo(set.Describe().ToJson(false)),
                "refresh the layout file and rerun make_fixtures.py");
        }

        [Test]
        public void AModelWithoutTheMetadataEntryIsRefused() =>
            AssertRefused("bad-no-metadata.onnx", "no 'temporalik' entry in its metadata_props");

        [Test]
        public void MetadataThatIsNotJsonIsRefusedWithItsPosition() =>
            AssertRefused("bad-json.onnx", "metadata 'temporalik'", ":1:");

        [Test]
        public void AnotherFormatIsRefused() =>
            AssertRefused("bad-format.onnx", "\"someone-elses-model\"", "expected \"temporalik-model\"");

        [Test]
        public void ANewerFormatVersionIsRefused() =>
            AssertRefused("bad-version.onnx", "formatVersion is 99", "update the package");

        [Test]
        public void AFeatureConfigurationThisRuntimeLacksIsRefusedByName() =>
            AssertRefused("bad-feature-name.onnx", "quaternion-soup", "head-aligned, paper");

        [Test]
        public void ALayoutVersionThisRuntimeLacksIsRefused() =>
            AssertRefused("bad-layout-version.onnx", "version 7");

        [Test]
        public void NormalisationOutsideTheGraphIsRefused() =>
            AssertRefused("bad-normalization.onnx", "\"runtime\"", "baked");

        [Test]
        public void AGraphInputOfTheWrongWidthIsRefusedWithBothSizes() =>
            AssertRefused("bad-input-size.onnx",
                "input 'x' has 27 features but its metadata layout 'head-aligned' needs 35");

        [Test]
        public void AGraphOutputOfTheWrongWidthIsRefusedWithBothSizes() =>
            AssertRefused("bad-output-size.onnx", "output 'y' has 128 values", "'paper' decodes 129");

        [Test]
        public void LstmSizesThatDisagreeWithTheGraphAreRefused() =>
            AssertRefused("bad-hidden.onnx", "lstm 1 x 16", "1 layers x 4 hidden units");

        [Test]
        public void GraphTensorsWithOtherNamesAreRefused() =>
            AssertRefused("bad-names.onnx", "no input 'x'");

        [Test]
        public void ABrokenSkeletonIsRefusedWithItsPosition() =>
            AssertRefused("bad-skeleton.onnx", "expected 21 parents");

        [Test]
        public void ThePredictorRefusesAsTheMetadataDoes()
        {
            var e = Assert.Throws<ModelException>(() =>
                new PosePredictor(ModelFixtures.Bytes("bad-input-size.onnx"), "bad-input-size.onnx"));
            Assert.That(e.Message, Does.Contain("needs 35"));
        }
    }
}
