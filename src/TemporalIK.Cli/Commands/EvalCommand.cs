using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using Spectre.Console;
using TemporalIK.Cli.Rendering;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Inference;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik eval MODEL DATA...</c>: the model and baselines against mocap, through ONNX Runtime.
    /// </summary>
    public static class EvalCommand
    {
        public static Command Create()
        {
            var model = new Argument<FileInfo>("model") { Description = "The .onnx model to evaluate." };
            var data = new Argument<DirectoryInfo[]>("data")
            {
                Description = "Folders of mocap whose joints map to the canonical skeleton: .bvh, or .amc with its "
                    + ".asf beside it.",
                Arity = ArgumentArity.OneOrMore,
            };
            var compare = new Option<string[]>("--compare")
            {
                Description = "Other models in the same run, each with the same --post rows, as NAME=PATH " +
                    "(e.g. paper=runs/paper/model.onnx).",
                AllowMultipleArgumentsPerToken = true,
            };
            var meanPose = new Option<DirectoryInfo>("--mean-pose")
            {
                Description = "A data set folder (its y.npy) whose mean output is the mean-pose baseline.",
            };
            var noBaselines = new Option<bool>("--no-baselines")
            {
                Description = "Skip the rest-pose and mean-pose baselines.",
            };
            var output = new Option<DirectoryInfo>("--out", "-o")
            {
                Description = "Folder for eval.md, eval.json and eval-joints.png.",
            };
            var json = new Option<bool>("--json") { Description = "Print the results as JSON instead of tables." };
            var body = new Option<EvaluationBody>("--body")
            {
                Description = "What models are told of each performer's proportions: TPose (the arm span a T-pose " +
                    "measures, the default), Full (the hip height too, as if the wearer stated it) or None",
                DefaultValueFactory = _ => EvaluationBody.TPose,
            };
            var skeleton = new Option<EvaluationSkeleton>("--skeleton")
            {
                Description = "Score poses on the performer's own skeleton (default) or on each estimator's skeleton " +
                    "(the model's reference scaled to the body size).",
                DefaultValueFactory = _ => EvaluationSkeleton.Performer,
            };
            var post = new Option<string>("--post")
            {
                Description = "Post-processing configurations to score beside the raw network, one row each (the " +
                    "network runs once): a comma-separated list of " +
                              PostProcessingConfigurations.Stages
                              + ", stages joined by '+', e.g. none,smooth,pin,ground,all.",
            };
            var postSet = new Option<string[]>("--post-set")
            {
                Description = "Override a post-processing setting for every --post row, as FIELD=VALUE (a " +
                    "PoseProcessorSettings field, e.g. ContactSpeed=0.8).",
                AllowMultipleArgumentsPerToken = true,
            };
            var command = new Command("eval",
                "Evaluate a model (and baselines) on folders of mocap, stepping tick by tick as at run time.")
            {
                model, data, compare, meanPose, noBaselines, output, json, skeleton, body, post, postSet,
            };
            command.SetAction(parse =>
            {
                var estimators = new List<IPoseEstimator>();
                try
                {
                    var configurations = PostProcessingConfigurations.Parse(parse.GetValue(post),
                        PostProcessingConfigurations.Override(PoseProcessorSettings.Default, parse.GetValue(postSet)));
                    var main = new ModelEstimator("model", parse.GetValue(model).FullName);
                    // Every model gets the same post-processing rows, each after its source (which it reads).
                    void AddWithPost(ModelEstimator estimator)
                    {
                        estimators.Add(estimator);
                        foreach (var (name, settings) in configurations)
                            if (settings.HasValue)
                                estimators.Add(new PostProcessedEstimator(estimator.Name + "+" + name, estimator,
                                    settings.Value, () => estimator.Predictor.Calibration));
                    }
                    AddWithPost(main);
                    foreach (var spec in parse.GetValue(compare) ?? Array.Empty<string>())
                    {
                        int eq = spec.IndexOf('=');
                        if (eq <= 0) throw new ArgumentException($"--compare expects NAME=PATH, got '{spec}'");
                        AddWithPost(new ModelEstimator(spec.Substring(0, eq), spec.Substring(eq + 1)));
                    }
                    var metadata = main.Predictor.Metadata;
                    if (!parse.GetValue(noBaselines))
                    {
                        estimators.Add(new RestPoseBaseline(metadata.ReferenceSkeleton, metadata.ReferenceBodySize));
                        var meanDir = parse.GetValue(meanPose);
                        if (meanDir != null)
                            estimators.Add(
                                new MeanPoseBaseline(metadata.CreateFeatureSet(),
                                    NpyColumnMean.Read(Path.Combine(meanDir.FullName, "y.npy")),
                                metadata.ReferenceSkeleton, metadata.ReferenceBodySize));
                    }
                    var folders = parse.GetValue(data).Select(d => d.FullName).ToList();
                    var results = Run(metadata.FrameRate, folders, estimators, parse.GetValue(json),
                        parse.GetValue(skeleton), parse.GetValue(body));
                    var scoredOn = parse.GetValue(skeleton) == EvaluationSkeleton.Performer
                        ? "performer's skeleton" : "estimators' skeletons";
                    var title = $"Evaluation of {parse.GetValue(model).Name} (scored on the {scoredOn})";
                    var outDir = parse.GetValue(output);
                    if (outDir != null)
                    {
                        EvaluationReport.WriteAll(results, outDir.FullName, title);
                        EvaluationChart.Write(results, Path.Combine(outDir.FullName, EvaluationChart.File), title);
                        if (!parse.GetValue(json))
                        {
                            var markdown = Path.Combine(outDir.FullName, EvaluationReport.MarkdownFile);
                            AnsiConsole.MarkupLineInterpolated(
                                $"[grey]wrote {markdown}, {EvaluationReport.JsonFile}, {EvaluationChart.File}[/]");
                        }
                    }
                    if (parse.GetValue(json))
                        Console.WriteLine(EvaluationReport.Json(results)
                            .ToJsonString(new System.Text.Json.JsonSerializerOptions { WriteIndented = true }));
                    else Print(results);
                    return 0;
                }
                finally
                {
                    foreach (var e in estimators) e.Dispose();
                }
            });
            return command;
        }

        public static EvaluationResults Run(double frameRate, IReadOnlyList<string> folders,
            IReadOnlyList<IPoseEstimator> estimators, bool quiet,
            EvaluationSkeleton skeleton = EvaluationSkeleton.Performer, EvaluationBody body = EvaluationBody.TPose)
        {
            var runner = new EvaluationRunner(frameRate) { Skeleton = skeleton, Body = body };
            if (quiet || Console.IsOutputRedirected) return runner.Run(folders, estimators);
            EvaluationResults results = null;
            AnsiConsole.Progress()
                .Columns(new TaskDescriptionColumn(), new ProgressBarColumn(), new PercentageColumn(),
                    new RemainingTimeColumn())
                .Start(ctx =>
                {
                    var task = ctx.AddTask("evaluating");
                    results = runner.Run(folders, estimators, new ProgressCallback<EvaluationProgress>(p =>
                    {
                        task.MaxValue = p.MotionCount;
                        task.Value = p.MotionsDone;
                        task.Description = p.Motion;
                    }));
                });
            return results;
        }

        public static void Print(EvaluationResults results)
        {
            foreach (var g in results.Folders.Append(results.Overall))
            {
                var table = new Table().Title($"{g.Name} ({g.Accumulators[0].FrameCount} frames)")
                    .AddColumns("estimator", "joints cm", "lower cm", "hips cm", "head/left/right dev. cm",
                        "rot. Euler°", "rot. geodesic°", "jitter (truth) m/s³");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var s = g.Accumulators[e].Summarize();
                    table.AddRow(results.Estimators[e], $"{s.MeanJointPositionErrorCm:F2}",
                        $"{s.LowerBodyPositionErrorCm:F2}", $"{s.HipPositionErrorCm:F2}",
                        $"{s.DeviceDistanceCm[0]:F2} / {s.DeviceDistanceCm[1]:F2} / {s.DeviceDistanceCm[2]:F2}",
                        $"{s.MeanEulerErrorDeg:F2}",
                        $"{s.MeanGeodesicErrorDeg:F2}", $"{s.JitterPredicted:F1} ({s.JitterTruth:F1})");
                }
                AnsiConsole.Write(table);
                var ground = new Table().Title($"{g.Name}: devices and ground")
                    .AddColumns("estimator", "on device ≤0.5 cm % of reachable (head/left/right)",
                        "hands reachable %",
                        "device cm when reachable", "foot skating cm/s (truth)", "floor pen. cm (truth)",
                        "below floor % (truth)");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var s = g.Accumulators[e].Summarize();
                    ground.AddRow(results.Estimators[e],
                        $"{100 * s.PinnedFraction[0]:F1} / {100 * s.PinnedFraction[1]:F1} / " +
                        $"{100 * s.PinnedFraction[2]:F1}",
                        $"{100 * s.ReachableFraction[1]:F1} / {100 * s.ReachableFraction[2]:F1}",
                        $"{s.ReachableDeviceDistanceCm[0]:F2} / {s.ReachableDeviceDistanceCm[1]:F2} / " +
                            $"{s.ReachableDeviceDistanceCm[2]:F2}",
                        $"{s.FootSkatingCmPerS:F1} ({s.FootSkatingTruthCmPerS:F1})",
                        $"{s.FloorPenetrationCm:F2} ({s.FloorPenetrationTruthCm:F2})",
                        $"{100 * s.PenetratingFrameFraction:F1} ({100 * s.PenetratingFrameFractionTruth:F1})");
                }
                AnsiConsole.Write(ground);
                var contacts = new Table().Title($"{g.Name}: foot contacts against the mocap's labels")
                    .AddColumns("estimator", "precision", "recall", "contact s (count)",
                        "skating in true contact cm/s (mocap)", "true contact %");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var c = g.Contacts[e].Summarize();
                    contacts.AddRow(results.Estimators[e], EvaluationReport.Opt(c.Precision, 3),
                        EvaluationReport.Opt(c.Recall, 3),
                        $"{EvaluationReport.Opt(c.MeanContactSeconds)} ({c.ContactCount})",
                        $"{c.SkatingCmPerS:F1} ({c.SkatingTruthCmPerS:F1})", $"{100 * c.TrueContactFraction:F1}");
                }
                AnsiConsole.Write(contacts);
            }
        }
    }
}
