using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json.Nodes;
using System.Threading;
using Spectre.Console;
using TemporalIK.Core.Tracking;
using TemporalIK.Hid;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik hid list</c>: the HID devices hidapi sees; <c>temporalik hid record --device ID --layout L.json -o
    /// rec.csv</c>: a tracker recording from a HID tracker, decoded with a report layout.
    /// </summary>
    public static class HidCommands
    {
        static readonly CultureInfo s_Invariant = CultureInfo.InvariantCulture;

        /// <summary>The <c>hid</c> command group.</summary>
        public static Command Create()
        {
            var hid = new Command("hid",
                "HID trackers through hidapi: list devices, record one with a report layout (see hid-trackers.md).");
            hid.Subcommands.Add(CreateList());
            hid.Subcommands.Add(CreateRecord());
            return hid;
        }

        // ---- list -------------------------------------------------------------------------------------------------

        static Command CreateList()
        {
            var vendor = new Option<string>("--vid") { Description = "Only this vendor id (hexadecimal, e.g. 1209)." };
            var product = new Option<string>("--pid") { Description = "Only this product id (hexadecimal)." };
            var json = new Option<bool>("--json") { Description = "Print the devices as JSON." };
            var command = new Command("list",
                "Every HID interface hidapi sees: id (VID:PID[:SERIAL], what --device takes), usage, strings, path.")
            {
                vendor, product, json,
            };
            command.SetAction(parse =>
            {
                ushort vid = ParseHexId(parse.GetValue(vendor), "--vid");
                ushort pid = ParseHexId(parse.GetValue(product), "--pid");
                var devices = HidApi.Enumerate(vid, pid);
                var output = parse.InvocationConfiguration.Output;
                if (parse.GetValue(json)) output.WriteLine(DevicesJson(devices).ToJsonString());
                else PrintDevices(devices, output);
                return 0;
            });
            return command;
        }

        static ushort ParseHexId(string text, string option)
        {
            if (string.IsNullOrEmpty(text)) return 0;
            var digits = text.StartsWith("0x", StringComparison.OrdinalIgnoreCase) ? text.Substring(2) : text;
            if (!ushort.TryParse(digits, NumberStyles.HexNumber, s_Invariant, out var id))
                throw new ArgumentException($"{option}: expected a hexadecimal id from 0 to ffff, found '{text}'");
            return id;
        }

        /// <summary>What <c>hid list --json</c> prints: the library and every interface.</summary>
        public static JsonObject DevicesJson(IReadOnlyList<HidDeviceInfo> devices)
        {
            var list = new JsonArray();
            foreach (var d in devices)
                list.Add(new JsonObject
                {
                    ["id"] = d.Id.ToString(),
                    ["vendorId"] = d.VendorId.ToString("x4", s_Invariant),
                    ["productId"] = d.ProductId.ToString("x4", s_Invariant),
                    ["serialNumber"] = d.SerialNumber,
                    ["manufacturer"] = d.Manufacturer,
                    ["product"] = d.Product,
                    ["releaseNumber"] = d.ReleaseNumber.ToString("x4", s_Invariant),
                    ["usagePage"] = d.UsagePage.ToString("x4", s_Invariant),
                    ["usage"] = d.Usage.ToString("x4", s_Invariant),
                    ["interface"] = d.InterfaceNumber,
                    ["path"] = d.Path,
                });
            return new JsonObject
            {
                ["library"] = HidApi.LibraryName, ["version"] = HidApi.Version, ["devices"] = list,
            };
        }

        static void PrintDevices(IReadOnlyList<HidDeviceInfo> devices, TextWriter output)
        {
            var console = ConsoleOn(output);
            var plural = devices.Count == 1 ? "" : "s";
            console.MarkupLineInterpolated(
                $"hidapi {HidApi.Version} ({HidApi.LibraryName}): {devices.Count} HID interface{plural}");
            if (devices.Count == 0)
            {
                console.MarkupLine("none found (on Linux, devices this user may not read are not listed: " +
                                   "see hid-trackers.md for the udev rule)");
                return;
            }
            var table = new Table()
                .AddColumns("id (--device)", "usage", "manufacturer", "product", "interface", "path");
            foreach (var d in devices)
                table.AddRow(Markup.Escape(d.Id.ToString()), $"{d.UsagePage:x4}:{d.Usage:x4}",
                    Markup.Escape(d.Manufacturer ?? ""), Markup.Escape(d.Product ?? ""),
                    d.InterfaceNumber.ToString(s_Invariant), Markup.Escape(d.Path ?? ""));
            console.Write(table);
        }

        // ---- record -----------------------------------------------------------------------------------------------

        static Command CreateRecord()
        {
            var device = new Option<string>("--device")
            {
                Description = "The device: VID:PID, VID:PID:SERIAL or a path, as 'hid list' prints.", Required = true,
            };
            var layout = new Option<FileInfo>("--layout")
            {
                Description = "The report layout (JSON; see hid-trackers.md).", Required = true,
            };
            var output = new Option<FileInfo>("--out", "-o")
            {
                Description = "The tracker recording to write (CSV).", Required = true,
            };
            var duration = new Option<double?>("--duration")
            {
                Description = "Seconds to record (default: until Ctrl+C).",
            };
            var json = new Option<bool>("--json") { Description = "Print a JSON summary, not the progress lines." };
            var header = new RecordingHeaderOptions();
            var command = new Command("record",
                "Record a HID tracker into a tracker recording (CSV), printing reports per second and dropped " +
                "reports each second.")
            {
                device, layout, output, duration, json,
            };
            header.AddTo(command);
            command.SetAction(parse =>
            {
                var reportLayout = HidReportLayout.Read(parse.GetValue(layout).FullName);
                double? seconds = CheckDuration(parse.GetValue(duration));
                var recordingHeader = header.Read(parse, reportLayout.Name);
                using var reader = StartReader(reportLayout, parse.GetValue(device));
                using var cancel = CancelOnCtrlC();
                return Record(reader, parse.GetValue(output).FullName, seconds, parse.InvocationConfiguration.Output,
                    parse.InvocationConfiguration.Error, parse.GetValue(json), cancel.Token, recordingHeader);
            });
            return command;
        }

        /// <summary>A positive, finite duration or none.</summary>
        public static double? CheckDuration(double? seconds)
        {
            if (seconds is double s && (!(s > 0) || double.IsInfinity(s)))
                throw new ArgumentException(
                    $"--duration must be a positive number of seconds, found {s.ToString(s_Invariant)}");
            return seconds;
        }

        /// <summary>
        /// Opens the device once here, so that a missing device or library is an error at once, then starts a reader
        /// that reads it (and reopens it by the same id after a loss). Sample times are seconds since this call.
        /// </summary>
        public static HidTrackerReader StartReader(HidReportLayout layout, string deviceText)
        {
            var id = HidDeviceId.Parse(deviceText);
            IHidReportSource first = HidApi.Open(id);
            double start = HidTrackerReader.MonotonicSeconds();
            var reader = new HidTrackerReader(layout, () =>
            {
                var source = first ?? HidApi.Open(id);
                first = null;
                return source;
            }, () => HidTrackerReader.MonotonicSeconds() - start);
            reader.Start();
            return reader;
        }

        /// <summary>A cancellation that Ctrl+C triggers (instead of ending the process) until disposed.</summary>
        public static CancellationTokenSource CancelOnCtrlC()
        {
            var cancel = new CtrlC();
            Console.CancelKeyPress += cancel.OnCancelKeyPress;
            return cancel;
        }

        sealed class CtrlC : CancellationTokenSource
        {
            public void OnCancelKeyPress(object sender, ConsoleCancelEventArgs e)
            {
                e.Cancel = true;
                if (!IsCancellationRequested) Cancel();
            }

            protected override void Dispose(bool disposing)
            {
                Console.CancelKeyPress -= OnCancelKeyPress;
                base.Dispose(disposing);
            }
        }

        /// <summary>
        /// Takes every sample <paramref name="reader"/> queues (on this thread) until <paramref name="seconds"/> of
        /// wall time have passed, <paramref name="cancel"/> fires, or the reader ends by itself with its queue empty;
        /// calls <paramref name="each"/> per sample and <paramref name="everySecond"/> once a second and at the end.
        /// The thread is stopped before returning.
        /// </summary>
        public static void Pump(HidTrackerReader reader, double? seconds, CancellationToken cancel,
            Action<TrackerFrame> each, Action<double, bool> everySecond)
        {
            var batch = new TrackerFrame[256];
            double start = HidTrackerReader.MonotonicSeconds(), nextLine = 1;
            while (true)
            {
                int n = reader.Read(batch);
                for (int i = 0; i < n; i++) each(batch[i]);
                double elapsed = HidTrackerReader.MonotonicSeconds() - start;
                bool over = (seconds is double s && elapsed >= s) || cancel.IsCancellationRequested;
                if (!over && n == 0 && !reader.IsRunning)
                {
                    // The thread ended (unplugged without reconnecting, or failed): take what it left, then stop.
                    while ((n = reader.Read(batch)) > 0)
                        for (int i = 0; i < n; i++) each(batch[i]);
                    over = true;
                }
                if (over)
                {
                    reader.Stop();
                    while ((n = reader.Read(batch)) > 0)
                        for (int i = 0; i < n; i++) each(batch[i]);
                    everySecond(elapsed, true);
                    return;
                }
                if (elapsed >= nextLine)
                {
                    everySecond(elapsed, false);
                    nextLine = Math.Floor(elapsed) + 1;
                }
                if (n < batch.Length) Thread.Sleep(5);
            }
        }

        /// <summary>
        /// Records what <paramref name="reader"/> (started) delivers into <paramref name="outputPath"/> (tracker CSV),
        /// printing a progress line each second, or a JSON summary at the end. Returns the exit code: 2 (the reason on
        /// <paramref name="errors"/>) when the reader failed or delivered nothing. The file carries
        /// <paramref name="header"/> (null: none), written by the one writer the Unity recorder uses too.
        /// </summary>
        public static int Record(HidTrackerReader reader, string outputPath, double? seconds, TextWriter output,
            TextWriter errors, bool json, CancellationToken cancel, TrackerRecordingHeader header = null)
        {
            var samples = new TrackerRecordingBuilder { Header = header };
            samples.Begin(1024);
            long lastReports = 0;
            double lastElapsed = 0;
            Pump(reader, seconds, cancel, s => samples.Add(s), (elapsed, end) =>
            {
                long reports = reader.Reports;
                double rate = elapsed > lastElapsed ? (reports - lastReports) / (elapsed - lastElapsed) : 0;
                lastReports = reports;
                lastElapsed = elapsed;
                if (json || end) return;
                bool failing = reader.LastError != null && reader.State != HidReaderState.Reading;
                var why = failing ? ": " + reader.LastError : "";
                output.WriteLine($"{elapsed,5:0} s: {rate,6:0} reports/s, {reader.Skipped} dropped " +
                                 $"({Dropped(reader)}), " +
                                 $"{samples.Count} samples; {reader.State}{why}");
            });
            if (reader.State == HidReaderState.Failed || samples.Count == 0)
            {
                errors.WriteLine($"error: nothing recorded from {reader.SourceName ?? "the device"}: " +
                                 (reader.LastError ?? "no report arrived"));
                return 2;
            }
            var recording = samples.End();
            recording.Write(outputPath);
            if (json)
                output.WriteLine(new JsonObject
                {
                    ["device"] = reader.SourceName, ["layout"] = reader.Layout.Name, ["output"] = outputPath,
                    ["samples"] = recording.Count, ["duration"] = recording.Duration, ["reports"] = reader.Reports,
                    ["shortReports"] = reader.ShortReports, ["otherReports"] = reader.OtherReports,
                    ["malformedReports"] = reader.MalformedReports, ["droppedSamples"] = reader.DroppedSamples,
                    ["losses"] = reader.Losses, ["state"] = reader.State.ToString(),
                }.ToJsonString());
            else
                output.WriteLine($"wrote {outputPath}: {recording.Count} samples over {recording.Duration:0.0} s " +
                                 $"from {reader.Reports} reports, {reader.Skipped} dropped ({Dropped(reader)}), " +
                                 $"{reader.Losses} losses");
            return 0;
        }

        /// <summary>The dropped reports by kind, for progress lines.</summary>
        public static string Dropped(HidTrackerReader reader) =>
            $"{reader.ShortReports} short, {reader.OtherReports} other id, {reader.MalformedReports} malformed, " +
            $"{reader.DroppedSamples} behind";

        static IAnsiConsole ConsoleOn(TextWriter output) => CommandConsole.Create(output);
    }
}
