using System;
using System.IO;
using System.Linq;
using System.Threading;
using NUnit.Framework;
using TemporalIK.Cli.Commands;
using TemporalIK.Core.Tracking;
using TemporalIK.Hid;
using TemporalIK.Tests.Hid;
using TemporalIK.Tests.Tracking;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// <c>hid record</c> writes the shared recording fixture byte for byte, as the Unity recorder's session does
    /// (TrackerRecordingHeaderTests): one writer, one format.
    /// </summary>
    public class HidRecordFixtureTests
    {
        [Test]
        public void HidRecordWritesTheSharedFixtureByteForByte()
        {
            var reported = RecordingFixture.Reported();
            var layout = HidReportLayout.Parse(HidTestLayouts.Float, "float.json");
            var encoder = new HidReportEncoder(layout);
            var reports = reported.Select(f =>
            {
                var report = new byte[layout.RequiredLength];
                encoder.Encode(f, report);
                return report;
            }).ToList();
            int calls = 0;
            var source = new FakeReportSource(reports, FakeReportSource.Ending.Unplugged, "fake");
            using var reader = new HidTrackerReader(layout, () => source,
                () => calls < reported.Count ? reported[calls++].Time : RecordingFixture.LostTime)
            {
                Reconnect = false,
            };
            reader.Start();
            var path = Path.Combine(Path.GetTempPath(),
                "temporalik-hid-fixture-" + Guid.NewGuid().ToString("N") + ".csv");
            try
            {
                int code = HidCommands.Record(reader, path, null, new StringWriter(), new StringWriter(), false,
                    CancellationToken.None, RecordingFixture.Header());

                Assert.That(code, Is.EqualTo(0));
                Assert.That(File.ReadAllText(path), Is.EqualTo(RecordingFixture.Expected));
            }
            finally
            {
                File.Delete(path);
            }
        }
    }
}
