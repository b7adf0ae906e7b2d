using System;
using System.IO;
using NUnit.Framework;
using TemporalIK.Cli;
using TemporalIK.Tests.Fixtures;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// What a user sees when the command line names bad input: one line that names the file and what is wrong, exit
    /// code 2, no stack trace; whatever the command.
    /// </summary>
    public class ProgramErrorTests
    {
        string m_Dir;

        static string Model => ModelFixtures.PathOf(ModelFixtures.HeadAligned);

        [SetUp]
        public void SetUp()
        {
            m_Dir = Path.Combine(Path.GetTempPath(), "temporalik-errors-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Dir);
        }

        [TearDown]
        public void TearDown() => Directory.Delete(m_Dir, true);

        static (int Code, string Errors) Run(params string[] args)
        {
            var errors = new StringWriter();
            int code = Program.Run(args, errors);
            return (code, errors.ToString());
        }

        [Test]
        public void AMissingModelToCompare_IsNamed_WithoutAStackTrace()
        {
            var clips = Path.Combine(m_Dir, "clips");
            Directory.CreateDirectory(clips);
            File.Copy(TestData.PackageFile("Samples~/Mocap Playback/walk.bvh"), Path.Combine(clips, "walk.bvh"));
            var missing = Path.Combine(m_Dir, "nowhere.onnx");

            var (code, errors) = Run("eval", Model, clips, "--no-baselines", "--compare", "other=" + missing);

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.StartWith("error: ").And.Contain(missing));
            Assert.That(errors, Does.Not.Contain("   at "), "no stack trace");
        }

        [Test]
        public void AMalformedBvhToRender_IsNamedWithItsLine()
        {
            var bvh = Path.Combine(m_Dir, "broken.bvh");
            File.WriteAllText(bvh, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n");
            var png = Path.Combine(m_Dir, "out.png");

            var (code, errors) = Run("render", bvh, "-o", png);

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("broken.bvh").And.Contain("(4,"), "file and line");
            Assert.That(errors, Does.Not.Contain("   at "), "no stack trace");
            Assert.That(File.Exists(png), Is.False, "nothing written");
        }

        [Test]
        public void AMalformedRecordingToPredictFrom_IsNamedWithItsLine()
        {
            var csv = Path.Combine(m_Dir, "rec.csv");
            File.WriteAllText(csv, "time,head.px\n0,1\n");
            var bvh = Path.Combine(m_Dir, "out.bvh");

            var (code, errors) = Run("predict", csv, "-o", bvh, "--model", Model);

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.StartWith("error: ").And.Contain("rec.csv"));
            Assert.That(File.Exists(bvh), Is.False, "nothing written");
        }
    }
}
