using System.IO;
using NUnit.Framework;
using TemporalIK.Core.Bvh;

namespace TemporalIK.Tests.Bvh
{
    public class BvhReaderTests
    {
        const string k_TwoJoints =
            "HIERARCHY\n" +
            "ROOT Hips\n" +
            "{\n" +
            "  OFFSET 1 2 3\n" +
            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n" +
            "  JOINT Spine\n" +
            "  {\n" +
            "    OFFSET 0 5.5 -0.25\n" +
            "    CHANNELS 3 Zrotation Xrotation Yrotation\n" +
            "    End Site\n" +
            "    {\n" +
            "      OFFSET 0 1e1 0\n" +
            "    }\n" +
            "  }\n" +
            "}\n" +
            "MOTION\n" +
            "Frames: 2\n" +
            "Frame Time: .0083333\n" +
            "1 2 3 10 20 30 -1 -2 -3\n" +
            "4 5 6 40 50 60 -4 -5 -6\n";

        [Test]
        public void ReadsHierarchyChannelsAndMotionAsWritten()
        {
            var doc = BvhReader.Parse(k_TwoJoints, "two.bvh");

            Assert.That(doc.SourceName, Is.EqualTo("two.bvh"));
            Assert.That(doc.Joints.Count, Is.EqualTo(3));
            Assert.That(doc.Root.Name, Is.EqualTo("Hips"));
            Assert.That(doc.Root.Offset.Y, Is.EqualTo(2f));
            Assert.That(doc.Root.Channels, Is.EqualTo(new[] { BvhChannel.XPosition, BvhChannel.YPosition, BvhChannel.ZPosition, BvhChannel.ZRotation, BvhChannel.YRotation, BvhChannel.XRotation }));
            Assert.That(doc.Joints[1].Name, Is.EqualTo("Spine"));
            Assert.That(doc.Joints[1].Parent, Is.SameAs(doc.Root));
            Assert.That(doc.Joints[1].ChannelStart, Is.EqualTo(6));
            Assert.That(doc.Joints[1].Channels, Is.EqualTo(new[] { BvhChannel.ZRotation, BvhChannel.XRotation, BvhChannel.YRotation }));
            Assert.That(doc.Joints[2].IsEndSite, Is.True);
            Assert.That(doc.Joints[2].Name, Is.EqualTo("Spine_End"));
            Assert.That(doc.Joints[2].Offset.Y, Is.EqualTo(10f));
            Assert.That(doc.ChannelCount, Is.EqualTo(9));
            Assert.That(doc.FrameCount, Is.EqualTo(2));
            Assert.That(doc.FrameTime, Is.EqualTo(0.0083333));
            Assert.That(doc.Frame(1).ToArray(), Is.EqualTo(new float[] { 4, 5, 6, 40, 50, 60, -4, -5, -6 }));
        }

        [Test]
        public void ReadsEveryFileOfTheSharedData()
        {
            var root = TestData.RequireData();
            int files = 0;
            foreach (var path in Directory.GetFiles(root, "*.bvh", SearchOption.AllDirectories))
            {
                var doc = BvhReader.Read(path);
                Assert.That(doc.FrameCount, Is.GreaterThan(0), path);
                Assert.That(doc.Motion.Length, Is.EqualTo(doc.FrameCount * doc.ChannelCount), path);
                files++;
            }
            Assert.That(files, Is.GreaterThan(300));
        }
    }
}
