using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using Spectre.Console;
using TemporalIK.Core.Features;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;
using TemporalIK.Tools.Datasets;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik dataset build</c>: training data from BVH folders (Documentation~/model-format.md).
    /// </summary>
    public static class DatasetCommands
    {
        public static Command Create()
        {
            var dataset = new Command("dataset", "Build training data sets from motion capture.");
            dataset.Subcommands.Add(CreateBuild());
            return dataset;
        }

        static (float, float) ParseRange(string option, string text, string example)
        {
            var (lo, hi) = ColonPair.Parse(text, option, $"MIN:MAX, e.g. {example}");
            return ((float)lo, (float)hi);
        }

        static Command CreateBuild()
        {
            var inputs = new Argument<string[]>("inputs")
            {
                Description = "Mocap folders (.bvh and .amc with its .asf beside it; searched recursively) or files",
                Arity = ArgumentArity.ZeroOrMore,
            };
            var output = new Option<string>("--output", "-o")
            {
                Description = "Output folder for x.npy, y.npy, dataset.json",
                Required = true,
            };
            var fps = new Option<double>("--fps")
            {
                Description = "Model tick rate in Hz",
                DefaultValueFactory = _ => 50,
            };
            var mirror = new Option<bool>("--mirror")
            {
                Description = "Add the left/right mirror image of every sequence",
            };
            var yawCopies = new Option<int>("--yaw-copies")
            {
                Description =
                    "Extra copies per take, each with a random root yaw and a varied body (scale, bone lengths)",
                DefaultValueFactory = _ => 0,
            };
            var seed = new Option<int>("--seed")
            {
                Description = "Random seed of the augmentation",
                DefaultValueFactory = _ => 1,
            };
            var features = new Option<string>("--features")
            {
                Description = "Feature configuration: " + string.Join(" | ", FeatureSetFactory.Names),
                DefaultValueFactory = _ => FeatureSetFactory.DefaultName,
            };
            features.AcceptOnlyFromAmong(FeatureSetFactory.Names.ToArray());
            var offsets = new Option<string>("--device-offsets")
            {
                Description = "JSON file of device offsets from the Head/LeftHand/RightHand joints (default: none)",
            };
            var scale = new Option<string>("--scale")
            {
                Description = "Overall body scale range of yaw copies, MIN:MAX",
                DefaultValueFactory = _ => "0.85:1.15",
            };
            var speed = new Option<string>("--speed")
            {
                Description = "Playback speed range of yaw copies, MIN:MAX (e.g. 0.8:1.25)",
                DefaultValueFactory = _ => "1:1",
            };
            var dropouts = new Option<float>("--dropouts")
            {
                Description = "Simulated tracking losses per minute in each yaw copy (a device, or all three, lost " +
                    "for 0.1-1.5 s; inputs as the runtime's guard feeds them)",
                DefaultValueFactory = _ => 0f,
            };
            var boneScale = new Option<float>("--bone-scale")
            {
                Description = "Largest relative bone length change of yaw copies",
                DefaultValueFactory = _ => 0.05f,
            };
            var armSpan = new Option<string>("--arm-span")
            {
                Description = "Reshape each yaw copy's body to an arm span (wrist to wrist in a T-pose, head " +
                    "heights) uniform in MIN:MAX (e.g. 0.80:1.00; default: each take's own)",
            };
            var hipHeight = new Option<string>("--hip-height")
            {
                Description = "Reshape each yaw copy's body to a hip height (head heights) uniform in MIN:MAX " +
                    "(e.g. 0.56:0.72; default: each take's own)",
            };
            var unknownArmSpan = new Option<float>("--unknown-arm-span")
            {
                Description = "Probability that a sequence tells the network no arm span (as without a T-pose)",
                DefaultValueFactory = _ => 0f,
            };
            var unknownHipHeight = new Option<float>("--unknown-hip-height")
            {
                Description = "Probability that a sequence tells the network no hip height (as for most wearers)",
                DefaultValueFactory = _ => 0f,
            };
            var minFrames = new Option<int>("--min-frames")
            {
                Description = "Drop sequences shorter than this many ticks",
                DefaultValueFactory = _ => 32,
            };
            var jobs = new Option<int>("--jobs")
            {
                Description = "Files processed at once",
                DefaultValueFactory = _ => Environment.ProcessorCount,
            };
            var strict = new Option<bool>("--strict")
            {
                Description = "Fail (write nothing) if any file cannot be used",
            };
            var json = new Option<bool>("--json") { Description = "Print the summary as JSON instead of tables" };
            var pairs = new Option<string[]>("--pair")
            {
                Description = "An aligned pair REC.csv=TAKE.bvh, or the folder 'temporalik align' wrote: inputs from " +
                    "the recorded devices, targets from the take (repeatable; no augmentation of pairs)",
            };

            var cmd = new Command("build",
                "Synthesise trackers from BVH motion, encode features and targets, write .npy arrays and " +
                "dataset.json.");
            cmd.Arguments.Add(inputs);
            foreach (
                var o in new Option[]
                { output, fps, mirror, yawCopies, seed, features, offsets, scale, speed, dropouts, boneScale, armSpan,
                    hipHeight, unknownArmSpan, unknownHipHeight, minFrames, jobs, strict, json, pairs })
                cmd.Options.Add(o);
            cmd.SetAction(parse =>
            {
                var options = new DatasetOptions
                {
                    Inputs = parse.GetValue(inputs) ?? Array.Empty<string>(),
                    Output = parse.GetValue(output),
                    FrameRate = parse.GetValue(fps),
                    Mirror = parse.GetValue(mirror),
                    YawCopies = parse.GetValue(yawCopies),
                    Seed = parse.GetValue(seed),
                    Features = parse.GetValue(features),
                    BoneScale = parse.GetValue(boneScale),
                    UnknownArmSpan = parse.GetValue(unknownArmSpan),
                    UnknownHipHeight = parse.GetValue(unknownHipHeight),
                    DropoutsPerMinute = parse.GetValue(dropouts),
                    MinFrames = parse.GetValue(minFrames),
                    Jobs = parse.GetValue(jobs),
                    Strict = parse.GetValue(strict),
                    CommandLine = "temporalik " + string.Join(" ", Environment.GetCommandLineArgs().Skip(1)),
                };
                try
                {
                    options.Pairs = (parse.GetValue(pairs) ?? Array.Empty<string>()).Select(RecordingPair.Parse)
                        .ToList();
                    if (options.Inputs.Count == 0 && options.Pairs.Count == 0)
                        throw new ArgumentException("give mocap folders or files, --pair REC.csv=TAKE.bvh, or both");
                    (options.ScaleMin, options.ScaleMax) = ParseRange("--scale", parse.GetValue(scale), "0.85:1.15");
                    (options.SpeedMin, options.SpeedMax) = ParseRange("--speed", parse.GetValue(speed), "0.8:1.25");
                    if (parse.GetValue(armSpan) is string span)
                        options.ArmSpanRange = ParseRange("--arm-span", span, "0.80:1.00");
                    if (parse.GetValue(hipHeight) is string hips)
                        options.HipHeightRange = ParseRange("--hip-height", hips, "0.56:0.72");
                    var offsetsPath = parse.GetValue(offsets);
                    if (offsetsPath != null) options.DeviceOffsets = DeviceOffsets.ReadFile(offsetsPath);
                    return Run(options, parse.GetValue(json));
                }
                catch (Exception e) when (e is ArgumentException || e is JsonFormatException || e is IOException)
                {
                    Console.Error.WriteLine("error: " + e.Message);
                    return 2;
                }
            });
            return cmd;
        }

        static int Run(DatasetOptions options, bool json)
        {
            var builder = new DatasetBuilder(options);
            int total = DatasetBuilder.FindSources(options.Inputs).Count + options.Pairs.Count;
            DatasetBuilder.Result result = null;
            if (json || Console.IsOutputRedirected)
            {
                result = builder.Build();
            }
            else
            {
                AnsiConsole.Progress()
                    .Columns(new TaskDescriptionColumn(), new ProgressBarColumn(), new PercentageColumn(),
                        new ElapsedTimeColumn(), new RemainingTimeColumn())
                    .Start(ctx =>
                    {
                        var task = ctx.AddTask($"{total} BVH files", maxValue: total);
                        var gate = new object();
                        result = builder.Build(new ProgressCallback<DatasetProgress>(_ =>
                        {
                            lock (gate) task.Increment(1);
                        }));
                    });
            }

            if (json) Console.WriteLine(Summary(result, options).ToJson());
            else Print(result, options);
            if (!result.Written) return 1;
            return 0;
        }

        static JsonValue Summary(DatasetBuilder.Result result, DatasetOptions options)
        {
            var issues = JsonValue.NewArray();
            foreach (var i in result.Issues) issues.Add(i.ToJson());
            return JsonValue.NewObject()
                .Set("output", options.Output)
                .Set("written", result.Written)
                .Set("files", result.Files.Count)
                .Set("rejectedFiles", result.RejectedFiles)
                .Set("sequences", result.Files.Sum(f => f.Sequences.Count))
                .Set("frames", (double)result.Rows)
                .Set("inputSize", result.InputSize)
                .Set("outputSize", result.OutputSize)
                .Set("bytes", (double)result.Bytes)
                .Set("seconds", Math.Round(result.Seconds, 2))
                .Set("issues", issues);
        }

        static void Print(DatasetBuilder.Result result, DatasetOptions options)
        {
            if (result.Issues.Count > 0)
            {
                var table = new Table().Border(TableBorder.Rounded).Title("Issues found in the data");
                table.AddColumn("file");
                table.AddColumn("kind");
                table.AddColumn(new TableColumn("frame").RightAligned());
                table.AddColumn("what");
                table.AddColumn("done");
                foreach (var i in result.Issues)
                    table.AddRow(Markup.Escape(i.Source), Markup.Escape(i.Kind), i.Frame >= 0 ? i.Frame.ToString() : "",
                        Markup.Escape(i.Message), Markup.Escape(i.Action));
                AnsiConsole.Write(table);
            }
            var rigs = result.Files.Where(f => !f.Rejected).GroupBy(f => f.Rig).Select(g => $"{g.Key} {g.Count()}");
            double minutes = result.Rows / options.FrameRate / 60;
            var summary = new Table().Border(TableBorder.Rounded).HideHeaders();
            summary.AddColumn("");
            summary.AddColumn("");
            summary.AddRow("files",
                $"{result.Files.Count - result.RejectedFiles} used ({string.Join(", ", rigs)}), " +
                $"{result.RejectedFiles} rejected");
            summary.AddRow("sequences", result.Files.Sum(f => f.Sequences.Count).ToString());
            summary.AddRow("frames", $"{result.Rows:N0} at {options.FrameRate:0.##} Hz ({minutes:0.0} min)");
            summary.AddRow("features", $"{options.Features}: {result.InputSize} inputs, {result.OutputSize} outputs");
            string speeds = options.SpeedMax > options.SpeedMin || options.SpeedMin != 1
                ? $" at {options.SpeedMin:0.##}-{options.SpeedMax:0.##}x speed" : "";
            string losses = options.DropoutsPerMinute > 0
                ? $", {options.DropoutsPerMinute:0.#} tracking losses a minute" : "";
            summary.AddRow("augmentation",
                $"{options.YawCopies} yaw copies{speeds}{losses}{(options.Mirror ? ", mirrored" : "")}");
            summary.AddRow("time", $"{result.Seconds:0.0} s");
            summary.AddRow("output", result.Written
                ? $"{Markup.Escape(options.Output)} ({result.Bytes / 1048576.0:0.0} MiB)"
                : "[red]nothing written[/]"
                + (options.Strict && result.RejectedFiles > 0 ? " (--strict and rejected files)"
                    : " (no usable motion)"));
            AnsiConsole.Write(summary);
        }
    }
}
