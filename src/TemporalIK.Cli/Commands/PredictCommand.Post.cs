using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using System.Text.Json.Nodes;
using Spectre.Console;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tools.Evaluation;
using TemporalIK.Tools.Prediction;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik predict REC.csv --post all -o OUT.bvh</c>: the recording stepped tick by tick and post-processed
    /// as the Unity driver shows it (<see cref="PostProcessedPrediction"/>), one BVH per recording.
    /// </summary>
    public static partial class PredictCommand
    {
        /// <summary>The post-processing options, added to <c>predict</c>.</summary>
        sealed class PostOptions
        {
            public readonly Option<string> Post = new Option<string>("--post")
            {
                Description = "Post-process as the Unity driver does, stepping the recording tick by tick: one of " +
                              PostProcessingConfigurations.Stages + ", stages joined by '+' (e.g. pin+ground; " +
                              "default none: the network alone).",
            };

            public readonly Option<string[]> Set = new Option<string[]>("--post-set")
            {
                Description = "Override a post-processing setting, as FIELD=VALUE (a PoseProcessorSettings field, " +
                              "e.g. FootLocking=false).",
                AllowMultipleArgumentsPerToken = true,
            };

            public IEnumerable<Option> All => new Option[] { Post, Set };

            /// <summary>
            /// The configuration's name (lower case), its overrides as given, and its settings; null settings for none
            /// (the network alone). The overrides are checked either way.
            /// </summary>
            public (string name, string[] overrides, PoseProcessorSettings? settings) Read(ParseResult parse)
            {
                var name = (parse.GetValue(Post) ?? "none").Trim().ToLowerInvariant();
                var overrides = parse.GetValue(Set) ?? Array.Empty<string>();
                return (name, overrides, PostProcessedPrediction.Configuration(name, overrides));
            }
        }

        static int PredictPostProcessed(string modelPath, string[] recordingPaths, string outPath, float? bodySize,
            bool json, string post, string[] overrides, PoseProcessorSettings settings)
        {
            var described = overrides.Length == 0 ? post : $"{post} with {string.Join(", ", overrides)}";
            bool many = recordingPaths.Length > 1;
            var outputs = many ? OutputsIn(recordingPaths, outPath) : new[] { outPath };
            if (outputs == null) return 2;
            var recordings = recordingPaths.Select(TrackerRecording.Read).ToArray();
            using var predictor = PosePredictor.Load(modelPath);
            if (bodySize is float h) predictor.BodySize = h;

            var motions = new SkeletalMotion[recordings.Length];
            if (json || Console.IsOutputRedirected)
            {
                for (int i = 0; i < recordings.Length; i++)
                    motions[i] = PostProcessedPrediction.Predict(predictor, recordings[i].Frames, settings);
            }
            else
            {
                AnsiConsole.Progress()
                    .Columns(new TaskDescriptionColumn(), new ProgressBarColumn(), new PercentageColumn(),
                        new RemainingTimeColumn())
                    .Start(ctx =>
                    {
                        for (int i = 0; i < recordings.Length; i++)
                        {
                            var task = ctx.AddTask(Path.GetFileName(recordingPaths[i]));
                            motions[i] = PostProcessedPrediction.Predict(predictor, recordings[i].Frames, settings,
                                new ProgressCallback<PredictionProgress>(p =>
                                {
                                    task.MaxValue = p.TickCount;
                                    task.Value = p.TicksDone;
                                }));
                        }
                    });
            }

            if (many) Directory.CreateDirectory(outPath);
            var summary = new JsonArray();
            for (int i = 0; i < motions.Length; i++)
            {
                Write(motions[i], outputs[i]);
                summary.Add(new JsonObject
                {
                    ["recording"] = recordingPaths[i], ["output"] = outputs[i], ["frames"] = motions[i].FrameCount,
                    ["frameRate"] = motions[i].FrameRate, ["bodySize"] = predictor.BodySize,
                });
                if (!json)
                {
                    var what = $"{motions[i].FrameCount} frames at {motions[i].FrameRate:F0} Hz " +
                        $"({motions[i].Duration:F1} s) from {recordings[i].Count} samples, body size " +
                        $"{predictor.BodySize:F2} m, post-processed: {described}";
                    AnsiConsole.MarkupLineInterpolated($"wrote [bold]{outputs[i]}[/]: {what}");
                }
            }
            if (json)
            {
                JsonObject result;
                if (many) result = new JsonObject { ["model"] = modelPath, ["post"] = post, ["recordings"] = summary };
                else
                {
                    result = (JsonObject)summary[0].DeepClone();
                    result.Insert(0, "model", modelPath);
                    result["post"] = post;
                }
                if (overrides.Length > 0)
                    result["postSet"] = new JsonArray(overrides.Select(o => (JsonNode)JsonValue.Create(o)).ToArray());
                Console.WriteLine(result.ToJsonString());
            }
            return 0;
        }
    }
}
