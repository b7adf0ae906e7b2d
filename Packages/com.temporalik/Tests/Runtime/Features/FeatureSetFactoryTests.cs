using System;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Tests.Features
{
    public class FeatureSetFactoryTests
    {
        [TestCase("head-aligned", 37, 133)]
        [TestCase("paper", 27, 129)]
        public void Describe_ThenCreateFromTheParsedText_RebuildsTheSameConfiguration(string name, int inputs,
            int outputs)
        {
            var layout = FeatureSetFactory.Create(name).Describe();
            var rebuilt = FeatureSetFactory.Create(JsonValue.Parse(layout.ToJson(), "model.json"));
            Assert.That(rebuilt.Name, Is.EqualTo(name));
            Assert.That(rebuilt.InputSize, Is.EqualTo(inputs));
            Assert.That(rebuilt.OutputSize, Is.EqualTo(outputs));
            Assert.That(rebuilt.Describe().ToJson(), Is.EqualTo(layout.ToJson()));
        }

        [Test]
        public void TheDefault_IsHeadAligned()
        {
            Assert.That(FeatureSetFactory.DefaultName, Is.EqualTo("head-aligned"));
            Assert.That(FeatureSetFactory.Names, Is.EquivalentTo(new[] { "head-aligned", "paper" }));
        }

        [Test]
        public void AnUnknownName_IsRefused_NamingItAndTheKnownOnes()
        {
            var text = "{\n  \"name\": \"quaternions\",\n  \"version\": 1\n}";
            var e = Assert.Throws<JsonFormatException>(() =>
                FeatureSetFactory.Create(JsonValue.Parse(text, "model.onnx")));
            Assert.That(e.Message,
                Does.Contain("model.onnx:2:11").And.Contain("\"quaternions\"").And.Contain("head-aligned, paper"));
            Assert.Throws<ArgumentException>(() => FeatureSetFactory.Create("quaternions"));
        }

        [Test]
        public void AWrongSize_IsRefused_NamingTheSize()
        {
            var layout = JsonValue.Parse(new HeadAlignedFeatureSet().Describe().ToJson());
            layout.Set("inputSize", 36);
            var e = Assert.Throws<JsonFormatException>(() => FeatureSetFactory.Create(layout));
            Assert.That(e.Message, Does.Contain("inputSize 36").And.Contain("37"));
        }

        [Test]
        public void TheFirstVersion_StillReads_WithoutProportionsOrContacts()
        {
            var layout = JsonValue.Parse(new HeadAlignedFeatureSet(1).Describe().ToJson());
            var set = FeatureSetFactory.Create(layout);
            Assert.That(set.InputSize, Is.EqualTo(35));
            Assert.That(set.OutputSize, Is.EqualTo(129));
            Assert.That(set.HasContacts, Is.False);
            Assert.That(set.Describe().ToJson(), Is.EqualTo(layout.ToJson()));
        }

        [Test]
        public void ADifferentField_IsRefused_NamingTheField()
        {
            var layout = JsonValue.Parse(new PaperFeatureSet().Describe().ToJson(), "meta.json");
            layout["output"][1].Set("kind", "quaternion");
            var e = Assert.Throws<JsonFormatException>(() => FeatureSetFactory.Create(layout));
            Assert.That(e.Message, Does.Contain("output field 1").And.Contain("Hips.rotation").And.Contain("sincos"));
        }

        [Test]
        public void ANewerVersion_IsRefused()
        {
            var layout = new HeadAlignedFeatureSet().Describe().Set("version", 3);
            var e = Assert.Throws<JsonFormatException>(() => FeatureSetFactory.Create(layout));
            Assert.That(e.Message, Does.Contain("version 3 is not supported"));
        }
    }
}
