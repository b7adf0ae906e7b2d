using System;
using System.IO;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tests.Tracking
{
    /// <summary>
    /// The recording header (<see cref="TrackerRecordingHeader"/>): written above the CSV columns, read back whole,
    /// absent in older files, and every malformed header refused with its file, line and column.
    /// </summary>
    public class TrackerRecordingHeaderTests
    {
        /// <summary>A source that shows one more sample each frame, as a live device does.</summary>
        sealed class LiveSource : ITrackerSampleSource
        {
            readonly System.Collections.Generic.List<TrackerFrame> m_Samples;

            public LiveSource(System.Collections.Generic.List<TrackerFrame> samples) => m_Samples = samples;

            public int Shown { get; set; }

            public int Discontinuity => 0;

            public bool TryGetFrame(out TrackerFrame frame)
            {
                frame = Shown > 0 ? m_Samples[Shown - 1] : default;
                return Shown > 0;
            }

            public int ReadSamples(double after, Span<TrackerFrame> samples)
            {
                int n = 0;
                for (int i = 0; i < Shown && n < samples.Length; i++)
                    if (m_Samples[i].Time > after) samples[n++] = m_Samples[i];
                return n;
            }
        }

        static string Write(TrackerRecording recording)
        {
            var writer = new StringWriter();
            recording.Write(writer);
            return writer.ToString();
        }

        [Test]
        public void TheRecordersSessionWritesTheSharedFixtureByteForByte()
        {
            var samples = RecordingFixture.Samples();
            var source = new LiveSource(samples);
            var session = new TrackerRecordingSession();
            session.Start(RecordingFixture.Header(), 16);
            for (int frame = 1; frame <= samples.Count; frame++)
            {
                source.Shown = frame;
                session.Update(source);
            }
            var path = Path.Combine(Path.GetTempPath(), "temporalik-fixture-" + Guid.NewGuid().ToString("N"),
                "rec.csv");
            try
            {
                Assert.That(session.Stop(path), Is.True);
                Assert.That(File.ReadAllText(path), Is.EqualTo(RecordingFixture.Expected));
            }
            finally
            {
                Directory.Delete(Path.GetDirectoryName(path), true);
            }
        }

        [Test]
        public void ASessionFrameAllocatesNothingWithinTheReservedRoom()
        {
            var samples =
                new System.Collections.Generic.List<TrackerFrame>(Inference.SyntheticTracking.Sampled(90, 20));
            var source = new LiveSource(samples);
            var session = new TrackerRecordingSession();
            session.Start(RecordingFixture.Header(), 2000);
            int frame = 0;
            void Frames()
            {
                for (int k = 0; k < 400; k++)
                {
                    source.Shown = ++frame;
                    session.Update(source);
                }
            }
            Assert.That(Allocations.Of(Frames), Is.EqualTo(0));
            Assert.That(session.SampleCount, Is.GreaterThanOrEqualTo(400));
        }

        [Test]
        public void TheHeaderReadsBackWhole()
        {
            var recording = TrackerRecording.Parse(RecordingFixture.Expected, "fixture.csv");

            var header = recording.Header;
            var expected = RecordingFixture.Header();
            Assert.That(header.Take, Is.EqualTo(expected.Take));
            Assert.That(header.StartedAt, Is.EqualTo(expected.StartedAt));
            Assert.That(header.DisplayRate, Is.EqualTo(8));
            Assert.That(header.ModelRate, Is.EqualTo(50));
            Assert.That(header.Head.Name, Is.EqualTo("test headset"));
            Assert.That(header.Head.Tracking, Is.EqualTo("finite values"));
            Assert.That(header.RightHand.Name, Is.EqualTo("test right"));
            Assert.That(header.Calibration.BodySize, Is.EqualTo(1.625f));
            Assert.That(header.Calibration.ArmSpan, Is.EqualTo(1.5f));
            Assert.That(header.Calibration.CapturedAt, Is.EqualTo("2026-05-01T09:58:00Z"));
            Assert.That(header.Calibration.Offsets.Head.Position, Is.EqualTo(new Vector3(0, 0.0625f, 0.125f)));
            Assert.That(header.Calibration.Offsets.LeftHand.Rotation, Is.EqualTo(new Quaternion(0, 0, 1, 0)));
            Assert.That(header.Calibration.Offsets.RightHand.Position, Is.EqualTo(Vector3.Zero));
            Assert.That(recording.Count, Is.EqualTo(5));
            Assert.That(recording.Frames[4].Head.IsTracked, Is.False);
            Assert.That(Write(recording), Is.EqualTo(RecordingFixture.Expected), "read and written again, unchanged");
        }

        [Test]
        public void AFileWithoutAHeaderReadsAsBeforeWithNoHeader()
        {
            var expected = RecordingFixture.Expected;
            var text = expected.Substring(expected.IndexOf("time,", StringComparison.Ordinal));

            var recording = TrackerRecording.Parse(text, "old.csv");

            Assert.That(recording.Header, Is.Null);
            Assert.That(recording.Count, Is.EqualTo(5));
            Assert.That(Write(recording), Is.EqualTo(text));
        }

        [Test]
        public void TheBuilderMeasuresTheDisplayRateWhenTheHeaderLeavesItOpen()
        {
            var builder = new TrackerRecordingBuilder { Header = new TrackerRecordingHeader { Take = "t" } };
            builder.Begin(8);
            foreach (var f in RecordingFixture.Samples()) builder.Add(f);

            var recording = builder.End();

            Assert.That(recording.Header.DisplayRate, Is.EqualTo(8), "one over the median interval");
            Assert.That(builder.Header.DisplayRate, Is.EqualTo(0), "the builder's header is left as it was");
        }

        static TrackerRecordingException Malformed(string header)
        {
            var columns = string.Join(",", TrackerRecording.HeaderColumns(false));
            var text = header + columns + "\n0,0,1.6,0,0,0,0,1,0,1,0,0,0,0,1,0,1,0,0,0,0,1\n";
            return Assert.Throws<TrackerRecordingException>(() => TrackerRecording.Parse(text, "bad.csv"));
        }

        [Test]
        public void AHeaderBlockMustStartWithTheVersionLine()
        {
            var e = Malformed("# just a comment\n# {}\n");

            Assert.That(e.Message, Does.StartWith("bad.csv:1:1:").And.Contain("# temporalik-recording 1"));
        }

        [Test]
        public void ANewerHeaderFormatIsRefusedByNumber()
        {
            var e = Malformed("# temporalik-recording 2\n# {}\n");

            Assert.That(e.Message, Does.StartWith("bad.csv:1:1:").And.Contain("header format 2"));
        }

        [Test]
        public void BrokenJsonIsNamedByItsLineAndColumnInTheFile()
        {
            var e = Malformed("# temporalik-recording 1\n# {\n#   \"take\": \"a\",\n#   \"modelRate\" 50\n# }\n");

            Assert.That(e.Line, Is.EqualTo(4));
            Assert.That(e.Column, Is.EqualTo(17), "where the colon should be");
            Assert.That(e.Message, Does.StartWith("bad.csv:4:17: header:"));
        }

        [Test]
        public void AValueOfTheWrongKindIsNamedWithItsMember()
        {
            var e = Malformed("# temporalik-recording 1\n# {\n#   \"modelRate\": \"fast\"\n# }\n");

            Assert.That(e.Message, Does.StartWith("bad.csv:3:").And.Contain("modelRate: expected a number of Hz"));
        }

        [Test]
        public void AnUnknownMemberIsRefused()
        {
            var e = Malformed("# temporalik-recording 1\n# {\n#   \"takes\": \"a\"\n# }\n");

            Assert.That(e.Message, Does.StartWith("bad.csv:3:").And.Contain("unknown header member \"takes\""));
        }

        [Test]
        public void ACalibrationOutOfRangeIsRefused()
        {
            var e = Malformed("# temporalik-recording 1\n# { \"calibration\": { \"bodySize\": 16.2 } }\n");

            Assert.That(e.Message, Does.StartWith("bad.csv:2:").And.Contain("bodySize"));
        }

        [Test]
        public void AHeaderBlockWithoutColumnsIsRefused()
        {
            var e = Assert.Throws<TrackerRecordingException>(() =>
                TrackerRecording.Parse("# temporalik-recording 1\n# {}\n", "bad.csv"));

            Assert.That(e.Message, Does.Contain("only the '#' header block"));
        }
    }
}
