using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using Spectre.Console;
using TemporalIK.Core.Tracking;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik align REC TAKE</c>: a tracker recording made with a mocap suit on, aligned in time with the take
    /// (cross-correlation of the vertical tracks, chunk lags, a clock model of offset, drift and dropped stretches),
    /// and the aligned, trimmed pair written (Documentation~/your-own-data.md).
    /// </summary>
    public static class AlignCommand
    {
        static readonly string[] s_Devices = { "head", "left", "right" };

        /// <summary>The <c>align</c> command.</summary>
        public static Command Create()
        {
            var recording = new Argument<FileInfo>("recording") { Description = "The tracker recording (CSV)." };
            var take = new Argument<FileInfo>("take") { Description = "The mocap take worn while recording (.bvh)." };
            var output = new Option<DirectoryInfo>("--out", "-o")
            {
                Description = "Folder for the aligned pair (RECORDING.csv, TAKE.bvh) and alignment.json.",
                DefaultValueFactory = _ => new DirectoryInfo("aligned"),
            };
            var json = new Option<bool>("--json") { Description = "Print the alignment as JSON." };
            var options = new AlignmentOptionSet();
            var command = new Command("align",
                "Align a tracker recording with the mocap take worn at the same time: offset, clock drift (ppm), " +
                "dropped stretches; write the pair resampled onto the take's frames and cut to their overlap.")
            {
                recording, take, output, json,
            };
            options.AddTo(command);
            command.SetAction(parse =>
            {
                var recordingPath = parse.GetValue(recording).FullName;
                var takePath = parse.GetValue(take).FullName;
                var folder = parse.GetValue(output).FullName;
                var outRecording = Path.Combine(folder, Path.GetFileNameWithoutExtension(recordingPath) + ".csv");
                var outTake = Path.Combine(folder, Path.GetFileNameWithoutExtension(takePath) + ".bvh");
                foreach (var written in new[] { outRecording, outTake })
                    if (written == recordingPath || written == takePath)
                        throw new ArgumentException(
                            $"--out {folder} would overwrite the input {written}; give another folder");
                var (rec, mocap, result) = Run(recordingPath, takePath, options.Read(parse));
                AlignedPair.Write(rec, mocap, result, outRecording, outTake);
                var report = result.ToJson();
                // Names relative to the folder, so the folder can move (dataset build --pair FOLDER reads them).
                report.Set("outputs", Core.Serialization.JsonValue.NewObject()
                    .Set("recording", Path.GetFileName(outRecording)).Set("take", Path.GetFileName(outTake)));
                report.WriteFile(Path.Combine(folder, "alignment.json"));
                var text = parse.InvocationConfiguration.Output;
                if (parse.GetValue(json)) text.WriteLine(report.ToJson(true));
                else
                {
                    var console = CommandConsole.Create(text);
                    Print(console, result, rec, mocap);
                    int frames = result.LastFrame - result.FirstFrame + 1;
                    console.MarkupLine(Markup.Escape(
                        $"wrote {outRecording} ({frames} samples at {mocap.FrameRate:0.##} Hz), {outTake} " +
                        $"({frames} frames), {Path.Combine(folder, "alignment.json")}"));
                }
                return 0;
            });
            return command;
        }

        /// <summary>Reads both files and aligns them; errors name the file and what was expected.</summary>
        public static (TrackerRecording Recording, MocapTake Take, AlignmentResult Result) Run(string recordingPath,
            string takePath, AlignmentOptions options)
        {
            if (!File.Exists(recordingPath))
                throw new FileNotFoundException($"{recordingPath}: no such tracker recording", recordingPath);
            var recording = TrackerRecording.Read(recordingPath);
            var take = MocapTake.Load(takePath);
            var result = new RecordingAligner(options).Align(recording, take, recordingPath);
            return (recording, take, result);
        }

        /// <summary>The summary, the chunk table and the steps, as <c>align</c> prints them.</summary>
        public static void Print(IAnsiConsole console, AlignmentResult r, TrackerRecording recording, MocapTake take)
        {
            var inv = CultureInfo.InvariantCulture;
            double rate = TrackerRecordingBuilder.MeasuredRate(recording.Frames);
            console.MarkupLine(Markup.Escape(
                $"{Path.GetFileName(r.Recording)} ({recording.Count} samples, {rate:0.##} Hz) on " +
                $"{Path.GetFileName(r.Take)} ({take.FrameCount} frames, {take.FrameRate:0.##} Hz, " +
                $"{take.Rig.Name} rig); " +
                (r.OffsetsApplied ? "the header's device offsets taken off" : "no offsets in the header: device " +
                    "heights against joint heights, lever arms solved")));
            var summary = new Table().Border(TableBorder.Rounded).HideHeaders();
            summary.AddColumn("");
            summary.AddColumn("");
            summary.AddRow("offset", $"{r.Offset.ToString("+0.000000;-0.000000", inv)} s (take time - recording " +
                                     "time at the recording's first sample)");
            summary.AddRow("clock", $"{r.Clock.RecordingClockPpm.ToString("+0.0;-0.0", inv)} ppm (" +
                                    (r.Clock.RecordingClockPpm >= 0 ? "the recording's clock runs fast" :
                                        "the recording's clock runs slow") + ")");
            summary.AddRow("segments", r.Drops.Count == 0 ? "1 (no dropped stretch)"
                : $"{r.Clock.Segments.Count} ({r.Drops.Count} step(s), below)");
            summary.AddRow("overlap", $"take frames {r.FirstFrame}-{r.LastFrame} " +
                                      $"({take.TimeOf(r.FirstFrame):0.000}-{take.TimeOf(r.LastFrame):0.000} s)");
            var fit = string.Join(", ", Enumerable.Range(0, 3).Select(d => double.IsNaN(r.FitExplained[d])
                ? $"{s_Devices[d]} -" : $"{s_Devices[d]} {r.FitExplained[d] * 100:0.00} % " +
                                        $"({r.FitResiduals[d] * 1000:0.0} mm rms)"));
            summary.AddRow("fit", fit + " of the joints' height variance explained");
            summary.AddRow("gaps", r.Gaps.Count == 0 ? "none" : string.Join(", ",
                r.Gaps.Select(g => $"{g.Seconds:0.000} s after {g.Start:0.000} s")));
            console.Write(summary);

            var chunks = new Table().Border(TableBorder.Rounded).Title("Chunks");
            chunks.AddColumn(new TableColumn("chunk").RightAligned());
            chunks.AddColumn("recording s");
            chunks.AddColumn(new TableColumn("lag s").RightAligned());
            chunks.AddColumn(new TableColumn("peak").RightAligned());
            chunks.AddColumn(new TableColumn("sharpness").RightAligned());
            chunks.AddColumn(new TableColumn("devices").RightAligned());
            chunks.AddColumn(new TableColumn("residual ms").RightAligned());
            chunks.AddColumn("used");
            foreach (var c in r.Chunks)
            {
                var found = c.Peak.Found;
                chunks.AddRow(c.Index.ToString(inv), $"{c.Start:0.00}-{c.End:0.00}",
                    found ? c.Peak.Lag.ToString("0.000000", inv) : "-",
                    found ? c.Peak.Peak.ToString("0.0000", inv) : "-",
                    found ? c.Peak.Sharpness.ToString("0.000", inv) : "-",
                    found ? c.Peak.Devices.ToString(inv) : "0",
                    double.IsNaN(c.Residual) ? "-" : (c.Residual * 1000).ToString("+0.000;-0.000", inv),
                    Markup.Escape(c.Used ? $"yes (segment {c.Segment})" : "no: " + c.Note));
            }
            console.Write(chunks);

            if (r.Drops.Count > 0)
            {
                var drops = new Table().Border(TableBorder.Rounded).Title("Dropped stretches");
                drops.AddColumn(new TableColumn("recording s").RightAligned());
                drops.AddColumn(new TableColumn("take s").RightAligned());
                drops.AddColumn(new TableColumn("lost s").RightAligned());
                foreach (var d in r.Drops)
                    drops.AddRow(d.RecordingTime.ToString("0.000", inv), d.TakeTime.ToString("0.000", inv),
                        d.Seconds.ToString("+0.0000;-0.0000", inv));
                console.Write(drops);
            }
            foreach (var w in r.Warnings) console.MarkupLine(Markup.Escape("warning: " + w));
        }
    }
}
