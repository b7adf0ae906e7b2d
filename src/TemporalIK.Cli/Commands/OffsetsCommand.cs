using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Numerics;
using Spectre.Console;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik offsets REC TAKE</c>: each device's constant offset on its joint, solved by least squares over a
    /// recording made with a mocap suit on (aligned first unless <c>--aligned</c>), with residuals; written as the
    /// device offsets JSON the tools read and, with <c>--profile</c>, as a Unity Calibration Profile asset.
    /// </summary>
    public static class OffsetsCommand
    {
        static readonly string[] s_Devices = { "head", "left", "right" };

        /// <summary>The <c>offsets</c> command.</summary>
        public static Command Create()
        {
            var recording = new Argument<FileInfo>("recording") { Description = "The tracker recording (CSV)." };
            var take = new Argument<FileInfo>("take") { Description = "The mocap take worn while recording (.bvh)." };
            var output = new Option<FileInfo>("--out", "-o")
            {
                Description = "Device offsets JSON to write (what --device-offsets reads).",
                DefaultValueFactory = _ => new FileInfo("offsets.json"),
            };
            var profile = new Option<FileInfo>("--profile")
            {
                Description = "Also write a Unity Calibration Profile asset (.asset) with these offsets and the " +
                              "take's body size and arm span, for the Temporal IK Driver.",
            };
            var aligned = new Option<bool>("--aligned")
            {
                Description = "The pair is already aligned ('align' wrote it): sample k is take frame k.",
            };
            var sameSpace = new Option<bool>("--same-space")
            {
                Description = "The tracking space is the mocap's (do not solve the turn and move between them).",
            };
            var rewrite = new Option<FileInfo>("--rewrite")
            {
                Description = "Write the recording moved into the take's space (the solved turn and move undone) to " +
                              "this CSV, for 'dataset build --pair': its header keeps the calibration it has (the " +
                              "T-pose taken before recording, as at run time) or, without one, gets the solved " +
                              "offsets with the take's body size.",
            };
            var solvedCalibration = new Option<bool>("--solved-calibration")
            {
                Description = "With --rewrite: put the solved offsets in the header even when it has a calibration.",
            };
            var json = new Option<bool>("--json") { Description = "Print the solution as JSON." };
            var options = new AlignmentOptionSet();
            var command = new Command("offsets",
                "Solve each device's offset on its joint (rotation and position) from a recording made with a mocap " +
                "suit on, with residuals; write them as device offsets JSON and optionally a Calibration Profile.")
            {
                recording, take, output, profile, aligned, sameSpace, rewrite, solvedCalibration, json,
            };
            options.AddTo(command);
            command.SetAction(parse =>
            {
                var recordingPath = parse.GetValue(recording).FullName;
                var takePath = parse.GetValue(take).FullName;
                TrackerRecording rec;
                MocapTake mocap;
                ClockModel clock;
                int first, last;
                AlignmentResult alignment = null;
                if (parse.GetValue(aligned))
                {
                    if (!File.Exists(recordingPath))
                        throw new FileNotFoundException($"{recordingPath}: no such tracker recording", recordingPath);
                    rec = TrackerRecording.Read(recordingPath);
                    mocap = MocapTake.Load(takePath);
                    clock = PairOffsets.AlignedClock(mocap);
                    first = 0;
                    last = Math.Min(mocap.FrameCount, rec.Count) - 1;
                    if (rec.Count < 2 || Math.Abs(rec.Frames[rec.Count - 1].Time - last / mocap.FrameRate) >
                        0.5 / mocap.FrameRate || rec.Count != mocap.FrameCount)
                        throw new InvalidDataException(
                            $"{recordingPath}: {rec.Count} samples over {rec.Duration:0.###} s, but {takePath} has " +
                            $"{mocap.FrameCount} frames at {mocap.FrameRate:0.##} Hz: not an aligned pair (one " +
                            "sample per frame, as 'align' writes); leave out --aligned to align them first");
                }
                else
                {
                    (rec, mocap, alignment) = AlignCommand.Run(recordingPath, takePath, options.Read(parse));
                    clock = alignment.Clock;
                    first = alignment.FirstFrame;
                    last = alignment.LastFrame;
                }
                var solution = PairOffsets.Solve(rec, mocap, clock, first, last, parse.GetValue(sameSpace));
                var offsets = solution.Offsets;
                var outPath = parse.GetValue(output).FullName;
                var folder = Path.GetDirectoryName(outPath);
                if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
                offsets.ToJson().WriteFile(outPath);
                var profilePath = parse.GetValue(profile)?.FullName;
                var calibration = BodyOf(mocap, offsets);
                if (profilePath != null)
                    CalibrationProfileAsset.Write(profilePath, calibration,
                        $"solved by temporalik offsets from {Path.GetFileName(recordingPath)} and " +
                        Path.GetFileName(takePath),
                        DateTime.UtcNow.ToString("yyyy-MM-dd'T'HH:mm:ss'Z'", CultureInfo.InvariantCulture));

                var rewritePath = parse.GetValue(rewrite)?.FullName;
                string kept = null;
                if (rewritePath != null)
                {
                    var header = rec.Header?.Calibration;
                    bool solved = header == null || parse.GetValue(solvedCalibration);
                    kept = solved ? "the solved offsets" : "its own calibration";
                    var recorded = solved
                        ? new RecordedCalibration(calibration.BodySize, calibration.ArmSpan, offsets,
                            DateTime.UtcNow.ToString("yyyy-MM-dd'T'HH:mm:ss'Z'", CultureInfo.InvariantCulture),
                            calibration.HipHeight)
                        : null;
                    var moved = PairOffsets.IntoTakeSpace(rec, solution, recorded);
                    var rewriteFolder = Path.GetDirectoryName(rewritePath);
                    if (!string.IsNullOrEmpty(rewriteFolder)) Directory.CreateDirectory(rewriteFolder);
                    moved.Write(rewritePath);
                }

                var text = parse.InvocationConfiguration.Output;
                var report = Json(solution, rec.Header?.Calibration, calibration, alignment, outPath, profilePath);
                if (rewritePath != null) report.Set("rewritten", rewritePath);
                if (parse.GetValue(json)) text.WriteLine(report.ToJson(true));
                else
                {
                    var console = CommandConsole.Create(text);
                    if (alignment != null)
                        console.MarkupLine(Markup.Escape(
                            $"aligned: offset {alignment.Offset:+0.000000;-0.000000} s, clock " +
                            $"{alignment.Clock.RecordingClockPpm:+0.0;-0.0} ppm, {alignment.Drops.Count} dropped " +
                            $"stretch(es), take frames {first}-{last}"));
                    Print(console, solution, rec.Header?.Calibration);
                    console.MarkupLine(Markup.Escape(
                        $"wrote {outPath}" + (profilePath != null ? $" and {profilePath} (body size " +
                                                                    $"{calibration.BodySize:0.000} m, arm span " +
                                                                    $"{calibration.ArmSpan:0.000} m, hip height " +
                                                                    $"{calibration.HipHeight:0.000} m)" : "")));
                    if (rewritePath != null)
                        console.MarkupLine(Markup.Escape(
                            $"wrote {rewritePath}: the recording in the take's space, its header with {kept}"));
                }
                return 0;
            });
            return command;
        }

        /// <summary>
        /// The take performer's body size, arm span and hip height (rest pose) with <paramref name="offsets"/>.
        /// </summary>
        public static BodyCalibration BodyOf(MocapTake take, DeviceOffsets offsets)
        {
            var skeleton = take.Motion.Skeleton;
            float size = BodySize.FromRestPose(skeleton);
            var proportions = BodyProportions.FromRestPose(skeleton);
            return new BodyCalibration(offsets.Head, offsets.LeftHand, offsets.RightHand, size,
                proportions.ArmSpan * size, proportions.HipHeight * size);
        }

        static double Degrees(Quaternion q)
        {
            double v = Math.Sqrt((double)q.X * q.X + (double)q.Y * q.Y + (double)q.Z * q.Z);
            return 2 * Math.Atan2(v, Math.Abs((double)q.W)) * 180 / Math.PI;
        }

        static double AngleBetween(Quaternion a, Quaternion b) =>
            Degrees(Quaternion.Conjugate(Quaternion.Normalize(a)) * Quaternion.Normalize(b));

        static void Print(IAnsiConsole console, DeviceOffsetSolution solution, RecordedCalibration header)
        {
            var inv = CultureInfo.InvariantCulture;
            var table = new Table().Border(TableBorder.Rounded).Title("Device offsets on their joints");
            table.AddColumn("device");
            table.AddColumn(new TableColumn("samples").RightAligned());
            table.AddColumn("position mm (joint frame)");
            table.AddColumn("rotation (x, y, z, w)");
            table.AddColumn(new TableColumn("angle deg").RightAligned());
            table.AddColumn(new TableColumn("rms mm").RightAligned());
            table.AddColumn(new TableColumn("max mm").RightAligned());
            table.AddColumn(new TableColumn("rms deg").RightAligned());
            table.AddColumn(new TableColumn("max deg").RightAligned());
            if (header != null) table.AddColumn("header's T-pose offset differs by");
            for (int d = 0; d < 3; d++)
            {
                var fit = solution[(TrackerDevice)d];
                if (fit == null)
                {
                    table.AddRow(s_Devices[d], "0", "-", "-", "-", "-", "-", "-", "-");
                    continue;
                }
                var p = fit.Offset.Position * 1000;
                var q = fit.Offset.Rotation;
                var cells = new System.Collections.Generic.List<string>
                {
                    s_Devices[d],
                    fit.Rejected > 0 ? $"{fit.Samples} ({fit.Rejected} left out)" : fit.Samples.ToString(inv),
                    $"{p.X:0.0}, {p.Y:0.0}, {p.Z:0.0}",
                    $"{q.X:0.0000}, {q.Y:0.0000}, {q.Z:0.0000}, {q.W:0.0000}",
                    Degrees(q).ToString("0.00", inv),
                    (fit.RmsPosition * 1000).ToString("0.0", inv),
                    (fit.MaxPosition * 1000).ToString("0.0", inv),
                    fit.RmsRotationDegrees.ToString("0.00", inv),
                    fit.MaxRotationDegrees.ToString("0.00", inv),
                };
                if (header != null)
                {
                    var h = header.Offsets[(TrackerDevice)d];
                    cells.Add($"{Vector3.Distance(h.Position, fit.Offset.Position) * 1000:0.0} mm, " +
                              $"{AngleBetween(h.Rotation, fit.Offset.Rotation):0.00} deg");
                }
                table.AddRow(cells.ToArray());
            }
            console.Write(table);
            console.MarkupLine(Markup.Escape(solution.SpaceSolved
                ? $"tracking space = mocap space turned {solution.SpaceYawDegrees:0.00} deg about +Y and moved " +
                  $"({solution.SpaceTranslation.X:0.000}, {solution.SpaceTranslation.Z:0.000}) m on the floor"
                : "tracking space taken as the mocap space (--same-space)"));
        }

        static JsonValue Json(DeviceOffsetSolution solution, RecordedCalibration header, BodyCalibration body,
            AlignmentResult alignment, string output, string profile)
        {
            var devices = JsonValue.NewObject();
            string[] keys = { "head", "leftHand", "rightHand" };
            for (int d = 0; d < 3; d++)
            {
                var fit = solution[(TrackerDevice)d];
                if (fit == null) continue;
                var p = fit.Offset.Position;
                var q = fit.Offset.Rotation;
                var entry = JsonValue.NewObject()
                    .Set("samples", fit.Samples)
                    .Set("rejected", fit.Rejected)
                    .Set("position", JsonValue.FromFloats(new[] { p.X, p.Y, p.Z }))
                    .Set("rotation", JsonValue.FromFloats(new[] { q.X, q.Y, q.Z, q.W }))
                    .Set("rmsMm", Math.Round(fit.RmsPosition * 1000, 3))
                    .Set("maxMm", Math.Round(fit.MaxPosition * 1000, 3))
                    .Set("rmsDeg", Math.Round(fit.RmsRotationDegrees, 4))
                    .Set("maxDeg", Math.Round(fit.MaxRotationDegrees, 4));
                if (header != null)
                {
                    var h = header.Offsets[(TrackerDevice)d];
                    entry.Set("headerDifferenceMm", Math.Round(Vector3.Distance(h.Position, p) * 1000, 3))
                        .Set("headerDifferenceDeg", Math.Round(AngleBetween(h.Rotation, q), 4));
                }
                devices.Set(keys[d], entry);
            }
            var json = JsonValue.NewObject()
                .Set("devices", devices)
                .Set("space", JsonValue.NewObject()
                    .Set("solved", solution.SpaceSolved)
                    .Set("yawDegrees", Math.Round(solution.SpaceYawDegrees, 4))
                    .Set("move", JsonValue.FromFloats(new[]
                    {
                        solution.SpaceTranslation.X, solution.SpaceTranslation.Z,
                    })))
                .Set("bodySize", body.BodySize)
                .Set("armSpan", body.ArmSpan)
                .Set("hipHeight", body.HipHeight)
                .Set("output", output);
            if (profile != null) json.Set("profile", profile);
            if (alignment != null) json.Set("alignment", alignment.ToJson());
            return json;
        }
    }
}
