using System;
using System.CommandLine;
using System.IO;
using Spectre.Console;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Cli.Commands
{
    /// <summary><c>temporalik predict REC.csv -o OUT.bvh</c>: a full-body motion from a tracker recording.</summary>
    public static class PredictCommand
    {
        public static Command Create()
        {
            var input = new Argument<FileInfo>("recording") { Description = "Tracker recording (CSV: time, head/left/right position and rotation in runtime space)." };
            var output = new Option<FileInfo>("--out", "-o") { Description = "The BVH file to write.", Required = true };
            var model = new Option<FileInfo>("--model") { Description = "The .onnx model (default: the shipped model)." };
            var height = new Option<float?>("--height") { Description = "The wearer's standing head height in metres (default: the model's reference body)." };
            var json = new Option<bool>("--json") { Description = "Print a JSON summary." };
            var command = new Command("predict", "Predict a full-body BVH from a tracker recording with the model.") { input, output, model, height, json };
            command.SetAction(parse =>
            {
                var modelPath = parse.GetValue(model)?.FullName ?? PackageAssets.DefaultModel;
                var recording = TrackerRecording.Read(parse.GetValue(input).FullName);
                using var predictor = PosePredictor.Load(modelPath);
                if (parse.GetValue(height) is float h) predictor.BodySize = h;
                var motion = predictor.PredictRecording(recording);
                var outPath = parse.GetValue(output).FullName;
                Write(motion, outPath);
                if (parse.GetValue(json))
                    Console.WriteLine(new System.Text.Json.Nodes.JsonObject
                    {
                        ["model"] = modelPath, ["recording"] = parse.GetValue(input).FullName, ["output"] = outPath,
                        ["frames"] = motion.FrameCount, ["frameRate"] = motion.FrameRate, ["bodySize"] = predictor.BodySize,
                    }.ToJsonString());
                else
                    AnsiConsole.MarkupLineInterpolated($"wrote [bold]{outPath}[/]: {motion.FrameCount} frames at {motion.FrameRate:F0} Hz ({motion.Duration:F1} s) from {recording.Count} samples, body size {predictor.BodySize:F2} m");
                return 0;
            });
            return command;
        }

        /// <summary>Writes a canonical motion as a right-handed, centimetre BVH (how most tools expect it).</summary>
        public static void Write(SkeletalMotion motion, string path)
        {
            var doc = SkeletalMotionExporter.ToBvh(motion, new BvhExportSettings { UnitScale = 0.01f, SourceName = path });
            BvhWriter.Write(doc, path);
        }
    }
}
