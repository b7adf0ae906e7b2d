using System;
using System.CommandLine;
using System.IO;
using System.Linq;
using Spectre.Console;
using TemporalIK.Cli.Rendering;
using TemporalIK.Core.Features;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik demo</c>: the shipped model on the shipped sample recording (made from a CMU clip by FK):
    /// writes the predicted BVH, a picture beside the mocap, and the evaluation figures, and says where.
    /// </summary>
    public static class DemoCommand
    {
        public static Command Create()
        {
            var output = new Option<DirectoryInfo>("--out", "-o")
            {
                Description = "Folder for the results.",
                DefaultValueFactory = _ => new DirectoryInfo("temporalik-demo"),
            };
            var model = new Option<FileInfo>("--model")
            {
                Description = "The .onnx model (default: the shipped model).",
            };
            var command = new Command("demo",
                "Run the shipped model on the shipped sample recording; write a BVH, pictures and the evaluation.")
            {
                output, model,
            };
            command.SetAction(parse =>
            {
                var outDir = parse.GetValue(output).FullName;
                Directory.CreateDirectory(outDir);
                var modelPath = parse.GetValue(model)?.FullName ?? PackageAssets.DefaultModel;
                var samples = PackageAssets.Samples;
                var clip = Directory.GetFiles(samples, "*.bvh").OrderBy(f => f, StringComparer.Ordinal).First();
                var recordingPath = Path.ChangeExtension(clip, ".trackers.csv");
                AnsiConsole.MarkupLineInterpolated($"model     [bold]{modelPath}[/]");
                var source = $"tracker poses synthesised from the CMU clip {Path.GetFileName(clip)}";
                AnsiConsole.MarkupLineInterpolated($"recording [bold]{recordingPath}[/] ({source})");

                // 1. Predict from the recording, exactly as `temporalik predict` does.
                var recording = TrackerRecording.Read(recordingPath);
                var predictedPath = Path.Combine(outDir, "predicted.bvh");
                // The wearer's measurements, as a T-pose calibration and a stated hip height give them (the Calibration
                // Profile's fields): here the clip's rest pose gives them. CMU's converted bodies carry their hips high
                // (0.69 of the head height, against a typical 0.60), so the hip height matters here.
                var restSkeleton = CanonicalMotionLoader.Load(clip).Skeleton;
                float bodySize = BodySize.FromRestPose(restSkeleton);
                var proportions = BodyProportions.FromRestPose(restSkeleton);
                using (var predictor = PosePredictor.Load(modelPath))
                {
                    predictor.BodySize = bodySize;
                    predictor.Proportions = proportions;
                    var motion = predictor.PredictRecording(recording);
                    PredictCommand.Write(motion, predictedPath);
                    var what = $"{motion.FrameCount} frames ({motion.Duration:F1} s) at {motion.FrameRate:F0} Hz " +
                        $"for a body size (standing head height) of {bodySize:F2} m, arm span " +
                        $"{proportions.ArmSpan * bodySize:F2} m, hip height {proportions.HipHeight * bodySize:F2} m";
                    AnsiConsole.MarkupLineInterpolated($"predicted {what}");
                }

                // 2. Pictures: the mocap and the prediction overlaid, from the front and the side.
                var tracks = RenderCommand.LoadTracks(new[] { clip, predictedPath },
                    new[] { "mocap (ground truth)", "prediction" });
                var renderer = new StickFigureRenderer(tracks);
                var png = Path.Combine(outDir, "side-by-side.png");
                var gif = Path.Combine(outDir, "side-by-side.gif");
                renderer.RenderStrip(renderer.EvenFrames(6), png);
                renderer.RenderAnimation(4, gif);

                // 3. The evaluation figures on the clip, beside the rest-pose baseline.
                using var evaluated = new ModelEstimator("model", modelPath);
                using var rest = new RestPoseBaseline(evaluated.Predictor.Metadata.ReferenceSkeleton,
                    evaluated.Predictor.Metadata.ReferenceBodySize);
                var results = new EvaluationRunner(evaluated.Predictor.FrameRate) { Body = EvaluationBody.Full }
                    .Run(new[] { samples }, new IPoseEstimator[] { evaluated, rest });
                var title = $"Demo: {Path.GetFileName(clip)}";
                EvaluationReport.WriteAll(results, outDir, title);
                EvaluationChart.Write(results, Path.Combine(outDir, EvaluationChart.File), title);
                EvalCommand.Print(results);

                AnsiConsole.MarkupLine("wrote:");
                var reports = new[] { EvaluationReport.MarkdownFile, EvaluationReport.JsonFile, EvaluationChart.File };
                var written = new[] { predictedPath, png, gif }.Concat(reports.Select(r => Path.Combine(outDir, r)));
                foreach (var f in written)
                    AnsiConsole.MarkupLineInterpolated($"  {f}");
                return 0;
            });
            return command;
        }
    }
}
