using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using System.Text.Json.Nodes;
using Spectre.Console;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Inference.Batching;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik predict REC.csv -o OUT.bvh</c>: a full-body motion from a tracker recording;
    /// <c>temporalik predict A.csv B.csv ... -o DIR</c>: one BVH per recording, predicted together through one batched
    /// model call per tick; <c>temporalik predict --live hid ...</c>: live from a HID tracker (PredictCommand.Live.cs);
    /// <c>--post CONFIG</c>: stepped and post-processed as the Unity driver shows it (PredictCommand.Post.cs).
    /// </summary>
    public static partial class PredictCommand
    {
        /// <summary>Most recordings stepped together; more wait for a free slot.</summary>
        const int MaxBatch = 128;

        public static Command Create()
        {
            var input = new Argument<FileInfo[]>("recording")
            {
                Description = "Tracker recording(s) (CSV: time, head/left/right position and rotation in runtime " +
                    "space). Several are predicted together, batched.",
                Arity = ArgumentArity.ZeroOrMore,
            };
            var output = new Option<FileInfo>("--out", "-o")
            {
                Description = "The BVH file to write; with several recordings, the folder to write " +
                              "<recording name>.bvh into; with --live, optional: the session as a BVH.",
            };
            var model = new Option<FileInfo>("--model")
            {
                Description = "The .onnx model (default: the shipped model).",
            };
            var height = new Option<float?>("--height")
            {
                Description = "The wearer's standing head height in metres, for every recording (default: the " +
                    "model's reference body).",
            };
            var json = new Option<bool>("--json") { Description = "Print a JSON summary." };
            var sequential = new Option<bool>("--sequential")
            {
                Description = "One recording: run the network in one sequential pass instead of segments side " +
                              "by side (the default for recordings longer than eight warm-ups; each segment after " +
                              $"the first starts {SequenceSegmentation.DefaultWarmUpSeconds:0.#} s early).",
            };
            var command = new Command("predict", "Predict a full-body BVH from each tracker recording with the model " +
                                                 "(several recordings: batched, one BVH each), or live from a HID " +
                                                 "tracker (--live hid).")
            {
                input, output, model, height, json, sequential,
            };
            var live = new LiveOptions();
            foreach (var option in live.All) command.Options.Add(option);
            var post = new PostOptions();
            foreach (var option in post.All) command.Options.Add(option);
            command.SetAction(parse =>
            {
                var modelPath = parse.GetValue(model)?.FullName ?? PackageAssets.DefaultModel;
                var files = parse.GetValue(input);
                float? bodySize = parse.GetValue(height);
                var (postName, postOverrides, postSettings) = post.Read(parse);
                if (parse.GetValue(live.Live) != null)
                {
                    if (postSettings != null)
                        throw new ArgumentException(
                            "--post post-processes recordings; --live predicts the raw network");
                    if (files.Length > 0)
                        throw new ArgumentException(
                            "--live predicts from a device, not from recordings: give one or the other");
                    return PredictLive(parse, live, modelPath, parse.GetValue(output)?.FullName, bodySize,
                        parse.GetValue(json));
                }
                if (files.Length == 0)
                    throw new ArgumentException(
                        "give one or more tracker recordings (CSV), or --live hid with --layout and --device");
                var outPath = parse.GetValue(output)?.FullName
                    ?? throw new ArgumentException(
                        "option '--out' (-o) is required: the BVH file (or folder) to write");
                if (postSettings is PoseProcessorSettings settings)
                    return PredictPostProcessed(modelPath, files.Select(f => f.FullName).ToArray(), outPath, bodySize,
                        parse.GetValue(json), postName, postOverrides, settings);
                return files.Length == 1
                    ? PredictOne(modelPath, files[0].FullName, outPath, bodySize, parse.GetValue(json),
                        parse.GetValue(sequential))
                    : PredictMany(modelPath, files.Select(f => f.FullName).ToArray(), outPath, bodySize,
                        parse.GetValue(json));
            });
            return command;
        }

        static int PredictOne(string modelPath, string recordingPath, string outPath, float? bodySize, bool json,
            bool sequential = false)
        {
            var recording = TrackerRecording.Read(recordingPath);
            using var predictor = PosePredictor.Load(modelPath);
            if (bodySize is float h) predictor.BodySize = h;
            if (sequential) predictor.Segmentation = SequenceSegmentation.Sequential;
            var motion = predictor.PredictRecording(recording);
            Write(motion, outPath);
            if (json)
                Console.WriteLine(new JsonObject
                {
                    ["model"] = modelPath, ["recording"] = recordingPath, ["output"] = outPath,
                    ["frames"] = motion.FrameCount, ["frameRate"] = motion.FrameRate, ["bodySize"] = predictor.BodySize,
                }.ToJsonString());
            else
            {
                var what = $"{motion.FrameCount} frames at {motion.FrameRate:F0} Hz ({motion.Duration:F1} s) from " +
                    $"{recording.Count} samples, body size {predictor.BodySize:F2} m";
                AnsiConsole.MarkupLineInterpolated($"wrote [bold]{outPath}[/]: {what}");
            }
            return 0;
        }

        static int PredictMany(string modelPath, string[] recordingPaths, string outFolder, float? bodySize, bool json)
        {
            var outputs = OutputsIn(recordingPaths, outFolder);
            if (outputs == null) return 2;
            var recordings = recordingPaths.Select(TrackerRecording.Read).ToArray();
            var calibration = bodySize is float h ? BodyCalibration.Uncalibrated(h) : null;
            using var batch = BatchPosePredictor.Load(modelPath, Math.Min(recordings.Length, MaxBatch),
                AvatarSettings.Raw);
            var motions = batch.PredictRecordings(recordings.Select(r => (IReadOnlyList<TrackerFrame>)r.Frames)
                .ToArray(),
                recordings.Select(_ => calibration).ToArray());
            Directory.CreateDirectory(outFolder);
            var summary = new JsonArray();
            for (int i = 0; i < motions.Length; i++)
            {
                Write(motions[i], outputs[i]);
                float size = calibration?.BodySize ?? batch.Metadata.ReferenceBodySize;
                summary.Add(new JsonObject
                {
                    ["recording"] = recordingPaths[i], ["output"] = outputs[i], ["frames"] = motions[i].FrameCount,
                    ["frameRate"] = motions[i].FrameRate, ["bodySize"] = size,
                });
                if (!json)
                {
                    var what = $"{motions[i].FrameCount} frames at {motions[i].FrameRate:F0} Hz " +
                        $"({motions[i].Duration:F1} s) from {recordings[i].Count} samples, body size {size:F2} m";
                    AnsiConsole.MarkupLineInterpolated($"wrote [bold]{outputs[i]}[/]: {what}");
                }
            }
            if (json)
                Console.WriteLine(
                    new JsonObject
                    { ["model"] = modelPath, ["batch"] = batch.Capacity, ["recordings"] = summary }.ToJsonString());
            else
                AnsiConsole.MarkupLineInterpolated(
                    $"{motions.Length} recordings predicted together, up to {batch.Capacity} per model call");
            return 0;
        }

        /// <summary>
        /// The BVH file each of several recordings writes into <paramref name="outFolder"/>; null, the reason on
        /// stderr, when the folder is a .bvh file or two recordings would write one file.
        /// </summary>
        static string[] OutputsIn(string[] recordingPaths, string outFolder)
        {
            if (string.Equals(Path.GetExtension(outFolder), ".bvh", StringComparison.OrdinalIgnoreCase))
            {
                Console.Error.WriteLine(
                    $"{recordingPaths.Length} recordings write {recordingPaths.Length} BVH files: give a folder with " +
                    $"-o, not {outFolder}");
                return null;
            }
            var outputs = recordingPaths.Select(p =>
                Path.Combine(outFolder, Path.GetFileNameWithoutExtension(p) + ".bvh")).ToArray();
            var clash = outputs.GroupBy(o => o, StringComparer.OrdinalIgnoreCase).FirstOrDefault(g => g.Count() > 1);
            if (clash != null)
            {
                var names = recordingPaths.Where((p, i) =>
                    string.Equals(outputs[i], clash.Key, StringComparison.OrdinalIgnoreCase));
                Console.Error.WriteLine(
                    $"these recordings would all write {clash.Key}; give them different file names: " +
                    $"{string.Join(", ", names)}");
                return null;
            }
            return outputs;
        }

        /// <summary>Writes a canonical motion as a right-handed, centimetre BVH (how most tools expect it).</summary>
        public static void Write(SkeletalMotion motion, string path)
        {
            var doc = SkeletalMotionExporter.ToBvh(motion,
                new BvhExportSettings { UnitScale = 0.01f, SourceName = path });
            BvhWriter.Write(doc, path);
        }
    }
}
