using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Numerics;
using System.Text.Json;
using Microsoft.ML.OnnxRuntime;
using Microsoft.ML.OnnxRuntime.Tensors;
using Spectre.Console;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik bench</c>: the runtime's cost on this machine. Per-step latency of the bound, allocation-free
    /// path beside the common <c>InferenceSession.Run</c> + <c>NamedOnnxValue</c> path in the same run, bytes
    /// allocated per step, and offline throughput of the whole-sequence path. Single thread, as in a game.
    /// </summary>
    public static partial class BenchCommand
    {
        public static Command Create()
        {
            var model = new Option<string[]>("--model")
            {
                Description = "ONNX model to measure (default: the package's " + PackageAssets.DefaultModelFile +
                              "); repeat it to measure several in one run, one after the other",
            };
            var steps = new Option<int>("--steps")
            {
                Description = "Steps per measured loop",
                DefaultValueFactory = _ => 100_000,
            };
            var offline = new Option<int>("--offline-ticks")
            {
                Description = "Ticks of the offline recording (one hour at 50 Hz: 180,000)",
                DefaultValueFactory = _ => 180_000,
            };
            var json = new Option<bool>("--json") { Description = "Print the figures as JSON" };
            var avatars = new Option<string>("--avatars")
            {
                Description = "Measure many avatars instead: a list of counts such as 1,8,32,128; each batched in " +
                    "one call per tick beside the same avatars stepped one call each",
            };
            var avatarTicks = new Option<int>("--avatar-ticks")
            {
                Description = "Ticks per figure with --avatars",
                DefaultValueFactory = _ => 2000,
            };
            var warmUpData = new Option<string>("--warmup-data")
            {
                Description = "With --avatars: a folder of .bvh takes for the warm-up figure (default: " +
                    "../shared/data/cmu-val beside the repository, else a synthetic walk)",
            };
            var segmentData = new Option<string[]>("--segment-data")
            {
                Description = "Folders of .bvh takes for the segment error table (offline by segments against one " +
                              "sequential pass; default: ../shared/data/cmu-val, accad-val and mhad-val beside the " +
                              "repository; 'none': no table)",
            };
            var cmd = new Command("bench",
                "Measure per-step latency, allocations, full-frame cost and offline throughput of the runtime.");
            cmd.Options.Add(model);
            cmd.Options.Add(steps);
            cmd.Options.Add(offline);
            cmd.Options.Add(json);
            cmd.Options.Add(avatars);
            cmd.Options.Add(avatarTicks);
            cmd.Options.Add(warmUpData);
            cmd.Options.Add(segmentData);
            cmd.SetAction(parse =>
            {
                string[] paths;
                try
                {
                    paths = parse.GetValue(model) is { Length: > 0 } given
                        ? given
                        : new[] { PackageAssets.DefaultModel };
                }
                catch (FileNotFoundException e)
                {
                    Console.Error.WriteLine($"{e.Message}; pass --model PATH");
                    return 2;
                }
                foreach (var path in paths)
                {
                    if (!File.Exists(path))
                    {
                        Console.Error.WriteLine($"model '{path}' does not exist");
                        return 2;
                    }
                }
                if (parse.GetValue(avatars) is string counts)
                    return Crowd(paths, counts, parse.GetValue(avatarTicks), parse.GetValue(warmUpData),
                        parse.GetValue(json));
                var results = new List<Result>();
                var segmentFolders = parse.GetValue(segmentData) is { Length: > 0 } folders
                    ? folders
                    : DefaultSegmentData();
                var takes = segmentFolders.Length == 1 && segmentFolders[0] == "none"
                    ? new List<string>()
                    : SegmentationError.Takes(segmentFolders);
                bool quiet = parse.GetValue(json);
                try
                {
                    foreach (var path in paths)
                    {
                        int stepCount = Math.Max(1000, parse.GetValue(steps));
                        var result = Run(path, stepCount, Math.Max(1, parse.GetValue(offline)), !quiet);
                        if (takes.Count > 0)
                        {
                            Status(!quiet, $"segment error table ({takes.Count} takes)");
                            var bytes = File.ReadAllBytes(path);
                            result.SegmentErrors = SegmentationError.Measure(bytes, Path.GetFileName(path), takes,
                                s_SegmentWarmUps);
                        }
                        results.Add(result);
                    }
                }
                catch (ModelException e)
                {
                    Console.Error.WriteLine(e.Message);
                    return 1;
                }
                if (quiet)
                    Console.WriteLine(JsonSerializer.Serialize(OneOrMany(results), s_Indented));
                else
                    foreach (var result in results) Print(result);
                return 0;
            });
            return cmd;
        }

        static readonly JsonSerializerOptions s_Indented = new JsonSerializerOptions { WriteIndented = true };

        // One model prints its object, as before several could be measured; several print an array.
        static object OneOrMany<T>(List<T> results) => results.Count == 1 ? results[0] : results;

        /// <summary>Warm-ups (seconds) of the segment error table.</summary>
        static readonly double[] s_SegmentWarmUps = { 0.5, 1, 2, 4 };

        static string[] DefaultSegmentData()
        {
            var root = RepoRoot();
            return root == null ? Array.Empty<string>() : new[] { "cmu-val", "accad-val", "mhad-val" }
                .Select(f => Path.Combine(root, "..", "shared", "data", f)).ToArray();
        }

        static int Crowd(string[] paths, string counts, int ticks, string warmUpData, bool json)
        {
            var results = new List<CrowdResult>();
            foreach (var path in paths)
            {
                int code = Crowd(path, counts, ticks, warmUpData, json, results);
                if (code != 0) return code;
            }
            if (json) Console.WriteLine(JsonSerializer.Serialize(OneOrMany(results), s_Indented));
            else if (results.Count > 1) PrintCrowdComparison(results);
            return 0;
        }

        static int Crowd(string path, string counts, int ticks, string warmUpData, bool json, List<CrowdResult> results)
        {
            int[] avatars;
            try
            {
                avatars = ParseAvatars(counts);
            }
            catch (FormatException e)
            {
                Console.Error.WriteLine(e.Message);
                return 2;
            }
            var root = RepoRoot();
            warmUpData ??= root == null ? null : Path.Combine(root, "..", "shared", "data", "cmu-val");
            CrowdResult result;
            try
            {
                result = RunCrowd(path, avatars, Math.Max(100, ticks), warmUpData, !json);
            }
            catch (ModelException e)
            {
                Console.Error.WriteLine(e.Message);
                return 1;
            }
            result.Weights = Weights(path);
            results.Add(result);
            if (!json) PrintCrowd(result);
            return 0;
        }

        static string Weights(string path)
        {
            using var predictor = PosePredictor.Load(path);
            return predictor.Metadata.Weights;
        }

        /// <summary>The figures of one run; medians of the per-step samples.</summary>
        public sealed class Result
        {
            public string Model { get; set; }
            public string Weights { get; set; }
            public long ModelBytes { get; set; }
            public string Machine { get; set; }
            public int InputSize { get; set; }
            public int OutputSize { get; set; }
            public int Layers { get; set; }
            public int Hidden { get; set; }
            public int Steps { get; set; }
            public double StepP50Us { get; set; }
            public double StepP99Us { get; set; }
            public double StepBytesPerStep { get; set; }
            public double ReferenceP50Us { get; set; }
            public double ReferenceP99Us { get; set; }
            public double ReferenceBytesPerStep { get; set; }
            public double ReferenceRatio { get; set; }
            public string FeatureSet { get; set; }
            public double FrameP50Us { get; set; }
            public double FrameP99Us { get; set; }
            public double FrameBytesPerStep { get; set; }
            public double DisplayFrameMeanUs { get; set; }
            public double DisplayFrameBytes { get; set; }
            public double PostP50Us { get; set; }
            public double PostP99Us { get; set; }
            public double PostBytesPerFrame { get; set; }
            public double PostSmoothingP50Us { get; set; }
            public double PostPinningP50Us { get; set; }
            public double PostGroundingP50Us { get; set; }
            public double PostGroundingContactsP50Us { get; set; }
            public double EncodeP50Us { get; set; }
            public double DecodeP50Us { get; set; }
            public int OfflineTicks { get; set; }
            public double OfflineSeconds { get; set; }
            public double OfflineFramesPerSecond { get; set; }
            public double OfflineFramesPerCpuSecond { get; set; }
            public double RecordingSeconds { get; set; }
            public double RecordingFramesPerSecond { get; set; }
            public double RecordingFramesPerCpuSecond { get; set; }
            public string RecordingSegmentation { get; set; }
            public List<SegmentedRow> Segmented { get; set; } = new List<SegmentedRow>();
            public List<SegmentationError.Row> SegmentErrors { get; set; } = new List<SegmentationError.Row>();
        }

        /// <summary>Offline model-only throughput by segments side by side (<see cref="LstmSession.RunSegmented"/>)
        /// with the default warm-up.</summary>
        public sealed class SegmentedRow
        {
            public int MaxRows { get; set; }
            public int Segments { get; set; }
            public double Seconds { get; set; }
            public double FramesPerSecond { get; set; }
            public double FramesPerCpuSecond { get; set; }
        }

        /// <summary>Rows per call measured for the offline segmented figure.</summary>
        static readonly int[] s_SegmentRows = { 4, 8, 16 };

        public static Result Run(string modelPath, int steps, int offlineTicks, bool progress)
        {
            var bytes = File.ReadAllBytes(modelPath);
            var result = new Result
            {
                Model = modelPath,
                Machine = $"{Environment.ProcessorCount} logical cores, " +
                    $"{System.Runtime.InteropServices.RuntimeInformation.OSDescription}",
                Steps = steps,
                OfflineTicks = offlineTicks,
            };
            using (var lstm = new LstmSession(bytes, Path.GetFileName(modelPath)))
            {
                result.InputSize = lstm.InputSize;
                result.OutputSize = lstm.OutputSize;
                result.Layers = lstm.Layers;
                result.Hidden = lstm.HiddenSize;
                Status(progress, "bound step");
                var (p50, p99, perStep) = MeasureBoundSteps(lstm, steps);
                result.StepP50Us = p50;
                result.StepP99Us = p99;
                result.StepBytesPerStep = perStep;

                Status(progress, "offline sequence");
                var x = new float[(long)offlineTicks * lstm.InputSize];
                for (int i = 0; i < x.Length; i++) x[i] = MathF.Sin(i * 0.013f);
                var y = new float[(long)offlineTicks * lstm.OutputSize];
                lstm.RunSequence(x.AsMemory(0, Math.Min(offlineTicks, 256) * lstm.InputSize), y); // warm-up
                var (wall, cpu) = Timed(() => lstm.RunSequence(x, y));
                result.OfflineSeconds = wall;
                result.OfflineFramesPerSecond = offlineTicks / wall;
                result.OfflineFramesPerCpuSecond = offlineTicks / cpu;

                double rate = ModelDescription.Read(lstm.Session, Path.GetFileName(modelPath)).FrameRate;
                var defaults = SequenceSegmentation.ForFrameRate(rate);
                foreach (int rows in s_SegmentRows)
                {
                    Status(progress, $"offline sequence by segments, up to {rows} rows per call");
                    var segmentation = new SequenceSegmentation(defaults.WarmUpTicks, rows, defaults.MaxRowTicks,
                        defaults.MinSegmentTicks);
                    int segments = 0;
                    var (w, c) = Timed(() => segments = lstm.RunSegmented(x, y, segmentation));
                    result.Segmented.Add(new SegmentedRow
                    {
                        MaxRows = rows, Segments = segments, Seconds = w,
                        FramesPerSecond = offlineTicks / w, FramesPerCpuSecond = offlineTicks / c,
                    });
                }
            }

            Status(progress, "full frame (features + inference + decode + FK)");
            using (var predictor = new PosePredictor(bytes, Path.GetFileName(modelPath)))
            {
                result.FeatureSet = predictor.Metadata.FeatureName;
                result.Weights = predictor.Metadata.Weights;
                result.ModelBytes = bytes.Length;
                result.RecordingSegmentation = predictor.Segmentation.ToString();
                var (p50, p99, perStep) = MeasureFrames(predictor, steps);
                result.FrameP50Us = p50;
                result.FrameP99Us = p99;
                result.FrameBytesPerStep = perStep;
                (result.DisplayFrameMeanUs, result.DisplayFrameBytes) = MeasureDisplayFrames(predictor, steps);
                (result.EncodeP50Us, result.DecodeP50Us) = MeasureFeatures(predictor.Metadata, predictor.Skeleton,
                    Math.Min(steps, 20_000));

                Status(progress, "post-processing (PoseProcessor: smoothing, head and hand pins, grounding)");
                MeasurePostProcessing(predictor, Math.Min(steps, 50_000), result);

                Status(progress,
                    $"offline recording ({offlineTicks:N0} samples at {predictor.FrameRate:0.#} Hz, PredictRecording)");
                var recording = new TrackerFrame[offlineTicks];
                for (int i = 0; i < recording.Length; i++) recording[i] = SyntheticFrame(i / predictor.FrameRate);
                predictor.PredictRecording(
                    new ArraySegment<TrackerFrame>(recording, 0, Math.Min(recording.Length, 500)), out _); // warm-up
                int frameCount = 0;
                var (wall, cpu) = Timed(() => frameCount = predictor.PredictRecording(recording, out _).FrameCount);
                result.RecordingSeconds = wall;
                result.RecordingFramesPerSecond = frameCount / wall;
                result.RecordingFramesPerCpuSecond = frameCount / cpu;
            }

            Status(progress, "reference Run + NamedOnnxValue");
            using (var options = LstmSession.CreateSessionOptions())
            using (var session = new InferenceSession(bytes, options))
            {
                var (p50, p99, perStep) = MeasureReference(session, result, Math.Min(steps, 20_000));
                result.ReferenceP50Us = p50;
                result.ReferenceP99Us = p99;
                result.ReferenceBytesPerStep = perStep;
                result.ReferenceRatio = p50 / result.StepP50Us;
            }
            return result;
        }

        static (double p50, double p99, double bytesPerStep) MeasureBoundSteps(LstmSession lstm, int steps)
        {
            var input = lstm.Input;
            for (int i = 0; i < 2000; i++) { input[i % input.Length] = i * 1e-3f; lstm.Step(); }
            var ticks = new long[steps];
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < steps; i++)
            {
                long t0 = Stopwatch.GetTimestamp();
                lstm.Input[i % lstm.InputSize] = (i & 1023) * 1e-3f;
                lstm.Step();
                ticks[i] = Stopwatch.GetTimestamp() - t0;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            return (Percentile(ticks, 0.50), Percentile(ticks, 0.99), (double)allocated / steps);
        }

        // The path most samples show: new tensors and NamedOnnxValues per call, outputs read back as tensors.
        static (double p50, double p99, double bytesPerStep) MeasureReference(InferenceSession session, Result shape,
            int steps)
        {
            var x = new float[shape.InputSize];
            var h = new float[shape.Layers * shape.Hidden];
            var c = new float[shape.Layers * shape.Hidden];
            var ticks = new long[steps];
            void One(int i)
            {
                x[i % x.Length] = (i & 1023) * 1e-3f;
                var inputs = new List<NamedOnnxValue>
                {
                    NamedOnnxValue.CreateFromTensor("x", new DenseTensor<float>(x, new[] { 1, 1, shape.InputSize })),
                    NamedOnnxValue.CreateFromTensor("h0",
                        new DenseTensor<float>(h, new[] { shape.Layers, 1, shape.Hidden })),
                    NamedOnnxValue.CreateFromTensor("c0",
                        new DenseTensor<float>(c, new[] { shape.Layers, 1, shape.Hidden })),
                };
                using var results = session.Run(inputs);
                foreach (var r in results)
                {
                    if (r.Name == "hn") h = r.AsTensor<float>().ToArray();
                    else if (r.Name == "cn") c = r.AsTensor<float>().ToArray();
                    else _ = r.AsTensor<float>()[0, 0, 0];
                }
            }
            for (int i = 0; i < 1000; i++) One(i);
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < steps; i++)
            {
                long t0 = Stopwatch.GetTimestamp();
                One(i);
                ticks[i] = Stopwatch.GetTimestamp() - t0;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            return (Percentile(ticks, 0.50), Percentile(ticks, 0.99), (double)allocated / steps);
        }

        static (double p50, double p99, double bytesPerStep) MeasureFrames(PosePredictor predictor, int steps)
        {
            var frames = new TrackerFrame[1000];
            for (int i = 0; i < frames.Length; i++) frames[i] = SyntheticFrame(i * predictor.TickPeriod);
            double period = predictor.TickPeriod;
            for (int i = 0; i < 2000; i++)
            {
                var f = frames[i % frames.Length]; f.Time = i * period; predictor.Step(f);
            }
            var ticks = new long[steps];
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < steps; i++)
            {
                var frame = frames[i % frames.Length];
                frame.Time = (i + 2000) * period;
                long t0 = Stopwatch.GetTimestamp();
                predictor.Step(frame);
                ticks[i] = Stopwatch.GetTimestamp() - t0;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            return (Percentile(ticks, 0.50), Percentile(ticks, 0.99), (double)allocated / steps);
        }

        // What a 90 Hz display loop pays per frame: one sample in (ticks run when due, 50 of 90 frames), one pose out.
        static (double meanUs, double bytesPerFrame) MeasureDisplayFrames(PosePredictor predictor, int frames)
        {
            predictor.Reset();
            var stepper = new FixedRateStepper(predictor);
            var pose = new CanonicalPose(predictor.Skeleton);
            var samples = new TrackerFrame[900];
            for (int i = 0; i < samples.Length; i++) samples[i] = SyntheticFrame(i / 90.0);
            void Frame(int i)
            {
                var sample = samples[i % samples.Length];
                sample.Time = i / 90.0;
                stepper.AddSample(sample);
                stepper.Evaluate(sample.Time, pose, out _);
            }
            for (int i = 0; i < 900; i++) Frame(i);
            var ticks = new long[frames];
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < frames; i++)
            {
                long t0 = Stopwatch.GetTimestamp();
                Frame(900 + i);
                ticks[i] = Stopwatch.GetTimestamp() - t0;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            // Frames with a tick and frames without alternate, so a median says little: the mean without the
            // slowest 1 % (the frames another process preempted on this shared machine).
            Array.Sort(ticks);
            int kept = Math.Max(1, (int)(frames * 0.99));
            double sum = 0;
            for (int i = 0; i < kept; i++) sum += ticks[i];
            return (sum / kept * 1e6 / Stopwatch.Frequency, (double)allocated / frames);
        }

        // The post-processing chain on the network's poses of a synthetic walk (all stages, then each alone), per pose
        // shown.
        static void MeasurePostProcessing(PosePredictor predictor, int frames, Result result)
        {
            const int poses = 1000;
            predictor.Reset();
            int n = TemporalIK.Core.Kinematics.CanonicalSkeleton.JointCount;
            var roots = new Vector3[poses];
            var rotations = new Quaternion[poses * n];
            var samples = new TrackerFrame[poses];
            for (int i = 0; i < poses; i++)
            {
                samples[i] = SyntheticFrame(i * predictor.TickPeriod);
                predictor.Step(samples[i]);
                roots[i] = predictor.Pose.RootPosition;
                Array.Copy(predictor.Pose.LocalRotations, 0, rotations, i * n, n);
            }
            var pose = new CanonicalPose(predictor.Skeleton);
            float dt = (float)predictor.TickPeriod;

            // A model's foot contacts for pose k: the feet planted in turn, one step per half second.
            FootContacts Contacts(int k)
            {
                float left = MathF.Sin(2 * MathF.PI * k * dt) > 0 ? 0.9f : 0.1f;
                return new FootContacts
                {
                    LeftHeel = left, LeftToe = left, RightHeel = 1 - left, RightToe = 1 - left, Known = true,
                };
            }

            (double p50, double p99, double bytes) Measure(PoseProcessorSettings settings, bool contacts = false)
            {
                var processor = new PoseProcessor(settings);
                var ticks = new long[frames];
                void Frame(int i)
                {
                    int k = i % poses;
                    pose.RootPosition = roots[k];
                    Array.Copy(rotations, k * n, pose.LocalRotations, 0, n);
                    pose.ComputeGlobals();
                    long t0 = Stopwatch.GetTimestamp();
                    var footContacts = contacts ? Contacts(k) : default;
                    processor.Process(pose, samples[k], i == 0 ? 0 : dt, footContacts);
                    ticks[i] = Stopwatch.GetTimestamp() - t0;
                }
                for (int i = 0; i < Math.Min(frames, 2000); i++) Frame(i);
                long before = GC.GetAllocatedBytesForCurrentThread();
                for (int i = 0; i < frames; i++) Frame(i);
                long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
                return (Percentile(ticks, 0.50), Percentile(ticks, 0.99), (double)allocated / frames);
            }

            var all = PoseProcessorSettings.Default;
            (result.PostP50Us, result.PostP99Us, result.PostBytesPerFrame) = Measure(all);
            var only = PoseProcessorSettings.None;
            only.Smoothing = true;
            result.PostSmoothingP50Us = Measure(only).p50;
            only = PoseProcessorSettings.None;
            only.PinHead = only.PinHands = true;
            result.PostPinningP50Us = Measure(only).p50;
            only = PoseProcessorSettings.None;
            only.Grounding = true;
            result.PostGroundingP50Us = Measure(only).p50;
            result.PostGroundingContactsP50Us = Measure(only, contacts: true).p50;
        }

        // The feature set alone, for the breakdown: encoding a tick, and decoding an output vector (with FK).
        static (double encode, double decode) MeasureFeatures(ModelDescription metadata,
            TemporalIK.Core.Kinematics.Skeleton skeleton, int steps)
        {
            var features = metadata.CreateFeatureSet();
            features.BodySize = metadata.ReferenceBodySize;
            var pose = new CanonicalPose(skeleton);
            var input = new float[features.InputSize];
            var output = new float[features.OutputSize];
            var random = new Random(1);
            for (int i = 0; i < output.Length; i++) output[i] = (float)(random.NextDouble() - 0.5);
            var encode = new long[steps];
            var decode = new long[steps];
            for (int i = 0; i < steps + 1000; i++)
            {
                var frame = SyntheticFrame(i / metadata.FrameRate);
                long t0 = Stopwatch.GetTimestamp();
                features.EncodeInput(frame, input);
                long t1 = Stopwatch.GetTimestamp();
                features.DecodeOutput(output, pose);
                long t2 = Stopwatch.GetTimestamp();
                if (i >= 1000)
                {
                    encode[i - 1000] = t1 - t0;
                    decode[i - 1000] = t2 - t1;
                }
            }
            return (Percentile(encode, 0.5), Percentile(decode, 0.5));
        }

        /// <summary>
        /// A smooth made-up motion of the devices: a slow walk on a circle, head bob, swinging hands.
        /// </summary>
        static TrackerFrame SyntheticFrame(double t)
        {
            double walk = 0.4 * t;
            var centre = new Vector3((float)(1.5 * Math.Sin(walk)), 0, (float)(1.5 * Math.Cos(walk)));
            var facing = Quaternion.CreateFromAxisAngle(Vector3.UnitY, (float)(walk + Math.PI / 2));
            float swing = (float)(0.25 * Math.Sin(3 * t));
            return new TrackerFrame
            {
                Time = t,
                Head = new TrackerPose(centre + new Vector3(0, 1.6f + 0.02f * (float)Math.Sin(6 * t), 0),
                    Quaternion.Normalize(facing
                        * Quaternion.CreateFromAxisAngle(Vector3.UnitX, (float)(0.15 * Math.Sin(2.1 * t))))),
                LeftHand = new TrackerPose(centre + Vector3.Transform(new Vector3(-0.25f, 1.0f, swing), facing),
                    Quaternion.Normalize(facing * Quaternion.CreateFromAxisAngle(Vector3.UnitX, swing))),
                RightHand = new TrackerPose(centre + Vector3.Transform(new Vector3(0.25f, 1.0f, -swing), facing),
                    Quaternion.Normalize(facing * Quaternion.CreateFromAxisAngle(Vector3.UnitX, -swing))),
            };
        }

        // Wall time, and the process's CPU time: on a shared machine the second leaves out the time other
        // processes had the core (the work is on this one thread; ONNX Runtime runs no pool of its own here).
        static (double wall, double cpu) Timed(Action action)
        {
            GC.Collect();
            var process = Process.GetCurrentProcess();
            var cpu0 = process.TotalProcessorTime;
            var sw = Stopwatch.StartNew();
            action();
            sw.Stop();
            process.Refresh();
            return (sw.Elapsed.TotalSeconds, (process.TotalProcessorTime - cpu0).TotalSeconds);
        }

        static double Percentile(long[] ticks, double q)
        {
            var sorted = (long[])ticks.Clone();
            Array.Sort(sorted);
            return sorted[(int)Math.Min(sorted.Length - 1, Math.Round(q * (sorted.Length - 1)))] * 1e6
                / Stopwatch.Frequency;
        }

        static void Status(bool show, string what)
        {
            if (show) AnsiConsole.MarkupLine($"[grey]measuring {Markup.Escape(what)}...[/]");
        }

        static void Print(Result r)
        {
            AnsiConsole.MarkupLine($"model [bold]{Markup.Escape(r.Model)}[/] ({r.Weights} weights, " +
                                   $"{r.ModelBytes:N0} bytes): {r.InputSize} in, {r.OutputSize} out, " +
                                   $"LSTM {r.Layers} x {r.Hidden}; {Markup.Escape(r.Machine)}");
            var table = new Table().AddColumn("measure").AddColumn("value").AddColumn("goal");
            table.AddRow("inference step p50 / p99 (bound, RunWithBinding)", $"{r.StepP50Us:F1} / {r.StepP99Us:F1} µs",
                "≤ 15 µs p50");
            table.AddRow($"bytes allocated per step ({r.Steps:N0} steps)", $"{r.StepBytesPerStep:G3}", "0");
            table.AddRow("reference p50 / p99 (Run + NamedOnnxValue)",
                $"{r.ReferenceP50Us:F1} / {r.ReferenceP99Us:F1} µs", "");
            table.AddRow("reference bytes allocated per step", $"{r.ReferenceBytesPerStep:N0}", "");
            table.AddRow("reference / bound (p50)", $"{r.ReferenceRatio:F2}x", "");
            table.AddRow(
                $"full frame p50 / p99 (PosePredictor.Step: features + inference + decode + FK, {r.FeatureSet})",
                $"{r.FrameP50Us:F1} / {r.FrameP99Us:F1} µs", "≤ 40 µs p50");
            table.AddRow(
                "display frame at 90 Hz, mean of the fastest 99 % (FixedRateStepper: sample in, ticks when due, pose " +
                "out)", $"{r.DisplayFrameMeanUs:F1} µs, {r.DisplayFrameBytes:G3} bytes", "");
            table.AddRow("  of which: encode features / decode + FK (p50)",
                $"{r.EncodeP50Us:F2} / {r.DecodeP50Us:F2} µs", "");
            table.AddRow("post-processing p50 / p99 per pose (PoseProcessor, all stages)",
                $"{r.PostP50Us:F2} / {r.PostP99Us:F2} µs, {r.PostBytesPerFrame:G3} bytes", "≤ 20 µs, 0 bytes");
            table.AddRow("  of which alone: smoothing / head + hand pins / grounding (p50)",
                $"{r.PostSmoothingP50Us:F2} / {r.PostPinningP50Us:F2} / {r.PostGroundingP50Us:F2} µs", "");
            table.AddRow("  grounding alone with a model's foot contacts (p50)",
                $"{r.PostGroundingContactsP50Us:F2} µs", "");
            table.AddRow($"bytes allocated per full frame ({r.Steps:N0} steps)", $"{r.FrameBytesPerStep:G3}", "0");
            table.AddRow($"offline model only, {r.OfflineTicks:N0} ticks (LstmSession.RunSequence)",
                $"{r.OfflineFramesPerSecond:N0} frames/s ({r.OfflineSeconds:F2} s); {r.OfflineFramesPerCpuSecond:N0} " +
                "per CPU second", "≥ 100,000 frames/s");
            foreach (var row in r.Segmented)
                table.AddRow(
                    $"  by segments side by side, up to {row.MaxRows} rows per call (RunSegmented, default warm-up)",
                    $"{row.FramesPerSecond:N0} frames/s ({row.Segments} segments, {row.Seconds:F2} s); " +
                    $"{row.FramesPerCpuSecond:N0} per CPU second", "");
            table.AddRow(
                $"offline recording, {r.OfflineTicks:N0} ticks " +
                $"(PredictRecording: all stages; {r.RecordingSegmentation})",
                $"{r.RecordingFramesPerSecond:N0} frames/s ({r.RecordingSeconds:F2} s); " +
                $"{r.RecordingFramesPerCpuSecond:N0} per CPU second",
                "≥ 100,000 frames/s");
            AnsiConsole.Write(table);
            if (r.SegmentErrors.Count > 0)
            {
                var errors = new Table()
                    .Title("offline by segments against one sequential pass (largest joint distance per tick, " +
                           "on the ticks kept by segments after the first)")
                    .AddColumns("warm-up s", "takes split", "warm starts", "ticks", "mean cm", "p99 cm", "max cm",
                        "worst at");
                foreach (var e in r.SegmentErrors)
                    errors.AddRow($"{e.WarmUpSeconds:0.##}", $"{e.SplitTakes} / {e.Takes}", $"{e.WarmStarts}",
                        $"{e.Ticks:N0}",
                        $"{e.MeanCm:F4}", $"{e.P99Cm:F4}", $"{e.MaxCm:F4}", Markup.Escape(e.Worst ?? ""));
                AnsiConsole.Write(errors);
            }
        }

        static string RepoRoot()
        {
            foreach (var start in new[] { Environment.CurrentDirectory, AppContext.BaseDirectory })
            {
                for (var dir = new DirectoryInfo(start); dir != null; dir = dir.Parent)
                    if (File.Exists(Path.Combine(dir.FullName, "TemporalIK.slnx"))) return dir.FullName;
            }
            return null;
        }
    }
}
