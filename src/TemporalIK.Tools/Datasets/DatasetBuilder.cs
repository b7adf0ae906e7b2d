using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Numerics;
using System.Threading;
using System.Threading.Tasks;
using TemporalIK.Core.Acclaim;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tools.Datasets
{
    /// <summary>
    /// Builds a training data set (Documentation~/model-format.md) from BVH files: canonical motion at the model's
    /// rate, glitches repaired or split and reported, offline augmentation (yaw copies with varied bodies, mirroring),
    /// tracker poses synthesised by FK, and the runtime's own feature code for inputs and targets. Files are processed
    /// in parallel; the output depends only on the inputs and options, not on the schedule.
    /// </summary>
    public sealed class DatasetBuilder
    {
        /// <summary>Version of the dataset.json layout this builder writes.</summary>
        public const int FormatVersion = 1;

        /// <summary>File name of the inputs array, one row per tick.</summary>
        public const string InputsFile = "x.npy";

        /// <summary>File name of the targets array, one row per tick.</summary>
        public const string TargetsFile = "y.npy";

        /// <summary>
        /// File name of the bodies array: per sequence, the rest offsets of its own skeleton in its body sizes (x, y,
        /// z of each canonical joint), so a training loss can place joints on each body rather than the reference.
        /// </summary>
        public const string BodiesFile = "bodies.npy";

        /// <summary>File name of the description: features, skeleton, sequences, augmentation, issues.</summary>
        public const string DescriptionFile = "dataset.json";

        static readonly int[] s_FootJoints =
        {
            CanonicalSkeleton.LeftFoot, CanonicalSkeleton.LeftToeBase,
            CanonicalSkeleton.RightFoot, CanonicalSkeleton.RightToeBase,
        };

        readonly DatasetOptions m_Options;
        readonly IFeatureSet m_Layout;

        /// <summary>A builder for <paramref name="options"/>; throws naming the first option out of range.</summary>
        public DatasetBuilder(DatasetOptions options)
        {
            m_Options = options ?? throw new ArgumentNullException(nameof(options));
            m_Layout = FeatureSetFactory.Create(options.Features);
            if (!(options.FrameRate > 0))
                throw new ArgumentException($"the frame rate must be positive, found {options.FrameRate}");
            if (options.YawCopies < 0)
                throw new ArgumentException($"--yaw-copies must be 0 or more, found {options.YawCopies}");
            if (!(options.ScaleMin > 0) || options.ScaleMax < options.ScaleMin)
            {
                throw new ArgumentException(
                    $"the scale range {options.ScaleMin}..{options.ScaleMax} is not a positive range");
            }
            if (!(options.SpeedMin > 0) || options.SpeedMax < options.SpeedMin || float.IsInfinity(options.SpeedMax))
            {
                throw new ArgumentException(
                    $"the speed range {options.SpeedMin}..{options.SpeedMax} is not a positive range");
            }
            if (!(options.DropoutsPerMinute >= 0) || float.IsInfinity(options.DropoutsPerMinute))
            {
                throw new ArgumentException(
                    $"--dropouts must be 0 or more per minute, found {options.DropoutsPerMinute}");
            }
            if (!(options.UnknownArmSpan >= 0 && options.UnknownArmSpan <= 1)
                || !(options.UnknownHipHeight >= 0 && options.UnknownHipHeight <= 1))
                throw new ArgumentException(
                    $"--unknown-arm-span and --unknown-hip-height are probabilities, 0 to 1; found " +
                    $"{options.UnknownArmSpan} and {options.UnknownHipHeight}");
            CheckRange(options.ArmSpanRange, BodyProportions.MinArmSpan, BodyProportions.MaxArmSpan, "--arm-span");
            CheckRange(options.HipHeightRange, BodyProportions.MinHipHeight, BodyProportions.MaxHipHeight,
                "--hip-height");
            if (!(options.BoneScale >= 0) || options.BoneScale >= 0.5f)
                throw new ArgumentException($"the bone scale must be in [0, 0.5), found {options.BoneScale}");
        }

        static void CheckRange((float Min, float Max)? range, float min, float max, string option)
        {
            if (range.HasValue
                && !(range.Value.Min >= min && range.Value.Max <= max && range.Value.Min <= range.Value.Max))
                throw new ArgumentException(
                    $"{option} {range.Value.Min}:{range.Value.Max} is not a range within {min}:{max} head heights");
        }

        /// <summary>
        /// One input BVH file: its path and its name in the data set (relative to its input folder's parent).
        /// </summary>
        public readonly struct SourceFile
        {
            /// <summary>
            /// The file at <paramref name="path"/>, listed as <paramref name="name"/>; with
            /// <paramref name="recording"/>, an aligned pair whose inputs come from that recording.
            /// </summary>
            public SourceFile(string path, string name, string recording = null)
            {
                Path = path;
                Name = name;
                Recording = recording;
            }

            /// <summary>The aligned recording the inputs come from (<see cref="AlignedPairs"/>), or null: FK.</summary>
            public string Recording { get; }

            /// <summary>Full path of the file.</summary>
            public string Path { get; }

            /// <summary>Name in the data set, e.g. cmu-train/01_07.bvh.</summary>
            public string Name { get; }
        }

        /// <summary>One sequence of rows, as dataset.json lists it.</summary>
        public sealed class Sequence
        {
            /// <summary>The file it comes from (<see cref="SourceFile.Name"/>).</summary>
            public string Source { get; set; }

            /// <summary>Name of the file's rig (<see cref="RigProfile.Name"/>).</summary>
            public string Rig { get; set; }

            /// <summary>Which stretch of the file, counted from 0, after splits at root jumps.</summary>
            public int Segment { get; set; }

            /// <summary>First frame of the stretch in the file.</summary>
            public int SourceStart { get; set; }

            /// <summary>Frame after the stretch's last in the file.</summary>
            public int SourceEnd { get; set; }

            /// <summary>First row of the sequence in x.npy and y.npy (set when written).</summary>
            public long Start { get; set; }

            /// <summary>Rows (ticks) of the sequence.</summary>
            public int Length { get; set; }

            /// <summary>Standing head height of the sequence's body, metres.</summary>
            public float BodySize { get; set; }

            /// <summary>The proportions of the sequence's body (its rest pose).</summary>
            public BodyProportions Proportions { get; set; }

            /// <summary>The proportions its inputs tell the network: the body's, or 0 where left unknown.</summary>
            public BodyProportions Given { get; set; }

            /// <summary>Whether this is the mirror image of the take.</summary>
            public bool Mirrored { get; set; }

            /// <summary>Yaw the take was turned by, degrees (0 for copy 0).</summary>
            public double YawDegrees { get; set; }

            /// <summary>Overall body scale of the copy (1 for copy 0).</summary>
            public float Scale { get; set; }

            /// <summary>Playback speed of the copy (1 = as captured).</summary>
            public float Speed { get; set; } = 1;

            /// <summary>Simulated tracking losses in the sequence.</summary>
            public int Dropouts { get; set; }

            internal float[] Inputs;
            internal float[] Targets;
            internal float[] Body;
        }

        /// <summary>What one file gave.</summary>
        public sealed class FileResult
        {
            /// <summary>The file.</summary>
            public SourceFile File { get; set; }

            /// <summary>Name of the detected rig, or null when the file was rejected before detection.</summary>
            public string Rig { get; set; }

            /// <summary>The file's frame rate, Hz.</summary>
            public double SourceFrameRate { get; set; }

            /// <summary>Frames of motion imported from the file.</summary>
            public int SourceFrames { get; set; }

            /// <summary>Whether the file gave nothing usable (its issue says why).</summary>
            public bool Rejected { get; set; }

            /// <summary>The sequences made of it, augmented copies included.</summary>
            public List<Sequence> Sequences { get; } = new List<Sequence>();

            /// <summary>What was repaired, dropped or rejected in it.</summary>
            public List<DatasetIssue> Issues { get; } = new List<DatasetIssue>();

            /// <summary>Rows of all its sequences.</summary>
            public int Rows => Sequences.Sum(s => s.Length);

            internal Skeleton Skeleton;
        }

        /// <summary>The outcome of <see cref="Build"/>.</summary>
        public sealed class Result
        {
            /// <summary>Every input file, in the order of <see cref="FindSources"/>.</summary>
            public IReadOnlyList<FileResult> Files { get; set; }

            /// <summary>Rows (ticks) of the data set.</summary>
            public long Rows { get; set; }

            /// <summary>Floats per input row.</summary>
            public int InputSize { get; set; }

            /// <summary>Floats per target row.</summary>
            public int OutputSize { get; set; }

            /// <summary>Every issue of every file.</summary>
            public IReadOnlyList<DatasetIssue> Issues { get; set; }

            /// <summary>Files that gave nothing usable.</summary>
            public int RejectedFiles { get; set; }

            /// <summary>
            /// False when <see cref="DatasetOptions.Strict"/> refused to write because of rejected files, or nothing
            /// was usable.
            /// </summary>
            public bool Written { get; set; }

            /// <summary>Wall-clock time of the build.</summary>
            public double Seconds { get; set; }

            /// <summary>Size of the written files.</summary>
            public long Bytes { get; set; }
        }

        /// <summary>The mocap files (.bvh, .amc) of the inputs (folders searched recursively), in a stable
        /// order.</summary>
        public static List<SourceFile> FindSources(IEnumerable<string> inputs)
        {
            var files = new List<SourceFile>();
            foreach (var input in inputs)
            {
                var full = Path.GetFullPath(input);
                if (Directory.Exists(full))
                {
                    var trimmed = full.TrimEnd(Path.DirectorySeparatorChar, Path.AltDirectorySeparatorChar);
                    var parent = Path.GetDirectoryName(trimmed) ?? trimmed;
                    var found = MocapFiles.InFolder(trimmed, true);
                    if (found.Count == 0)
                        throw new ArgumentException($"input folder '{input}' holds no .bvh or .amc files");
                    foreach (var f in found)
                        files.Add(new SourceFile(f, Path.GetRelativePath(parent, f).Replace('\\', '/')));
                }
                else if (File.Exists(full))
                {
                    var folder = Path.GetFileName(Path.GetDirectoryName(full));
                    var name = Path.GetFileName(full);
                    if (!string.IsNullOrEmpty(folder)) name = folder + "/" + name;
                    files.Add(new SourceFile(full, name));
                }
                else throw new ArgumentException($"input '{input}' is neither a folder nor a file");
            }
            var duplicate = files.GroupBy(f => f.Name, StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
            if (duplicate != null)
            {
                throw new ArgumentException(
                    $"two inputs are both named '{duplicate.Key}' in the data set; give each folder once");
            }
            return files;
        }

        /// <summary>
        /// Processes every file (in parallel, <see cref="DatasetOptions.Jobs"/> at once), then writes the arrays and
        /// the description unless <see cref="DatasetOptions.Strict"/> found unusable files.
        /// </summary>
        /// <param name="progress">
        /// Told once per file when it is done, from the worker thread that did it: reports may come from several
        /// threads at once and out of order, so <see cref="DatasetProgress.FilesDone"/> counts rather than ranks.
        /// </param>
        public Result Build(IProgress<DatasetProgress> progress = null)
        {
            var clock = Stopwatch.StartNew();
            var sources = FindSources(m_Options.Inputs);
            sources.AddRange(AlignedPairs.Sources(m_Options.Pairs));
            var twice = sources.GroupBy(f => f.Name, StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
            if (twice != null) throw new ArgumentException($"two sources are both named '{twice.Key}'; give each once");
            var results = new FileResult[sources.Count];
            var parallel = new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, m_Options.Jobs) };
            int done = 0;
            Parallel.For(0, sources.Count, parallel, i =>
            {
                results[i] = ProcessFile(sources[i]);
                progress?.Report(new DatasetProgress(Interlocked.Increment(ref done), sources.Count, results[i]));
            });

            var issues = results.SelectMany(r => r.Issues).ToList();
            var result = new Result
            {
                Files = results,
                InputSize = m_Layout.InputSize,
                OutputSize = m_Layout.OutputSize,
                Issues = issues,
                RejectedFiles = results.Count(r => r.Rejected),
                Rows = results.Sum(r => (long)r.Rows),
            };
            if ((m_Options.Strict && result.RejectedFiles > 0) || result.Rows == 0)
            {
                result.Seconds = clock.Elapsed.TotalSeconds;
                return result;
            }
            result.Bytes = Write(results);
            result.Written = true;
            result.Seconds = clock.Elapsed.TotalSeconds;
            return result;
        }

        /// <summary>
        /// Loads, repairs, splits, augments and encodes one file; never throws for a bad file (it is rejected instead).
        /// </summary>
        public FileResult ProcessFile(SourceFile file)
        {
            var result = new FileResult { File = file };
            SkeletalMotion motion;
            RigProfile rig;
            try
            {
                var document = MocapFiles.Read(file.Path);
                motion = CanonicalMotionLoader.Load(document, out rig);
            }
            catch (Exception e) when (!(e is OutOfMemoryException))
            {
                var message = e.Message.Contains(Path.GetFileName(file.Path), StringComparison.Ordinal)
                    ? e.Message
                    : $"{file.Path}: {e.Message}";
                result.Issues.Add(new DatasetIssue(file.Name, DatasetIssue.Rejected, -1, message, "skipped the file"));
                result.Rejected = true;
                return result;
            }
            result.Rig = rig.Name;
            result.SourceFrameRate = motion.FrameRate;
            result.SourceFrames = motion.FrameCount;
            result.Skeleton = motion.Skeleton;
            int fileFrame = rig.DropFirstFrame ? 1 : 0; // imported frame i is file frame i + fileFrame

            if (motion.FrameCount < 2)
            {
                Reject(result, $"{file.Path}: {motion.FrameCount} frame(s) of motion; expected a take of at least " +
                    $"{m_Options.MinFrames} frames at {m_Options.FrameRate:0.##} Hz");
                return result;
            }

            // Glitches first, at the source rate where they are single frames.
            var cuts = new List<int>();
            foreach (var jump in RootJumps.Find(motion, m_Options.JumpSpeed))
            {
                if (jump.IsSpike)
                {
                    MotionEdits.Interpolate(motion, jump.Frame - 1, jump.End);
                    result.Issues.Add(new DatasetIssue(file.Name, DatasetIssue.RootJump, jump.Frame + fileFrame,
                        $"the root jumps at {jump.Speed:0.0} m/s and comes back at frame {jump.End + fileFrame}",
                        $"interpolated the pose over frames {jump.Frame + fileFrame}-{jump.End - 1 + fileFrame}"));
                }
                else
                {
                    cuts.Add(jump.Frame);
                    result.Issues.Add(new DatasetIssue(file.Name, DatasetIssue.RootJump, jump.Frame + fileFrame,
                        $"the root jumps at {jump.Speed:0.0} m/s and does not come back", "split the take there"));
                }
            }
            // A pair's devices were worn on this floor: lifting the take alone would part it from them.
            if (file.Recording == null) LiftAboveFloor(motion, result, fileFrame);
            AlignedPairs.Loaded pair = null;
            if (file.Recording != null && (pair = AlignedPairs.Load(file, motion, fileFrame, out var why)) == null)
            {
                Reject(result, why);
                return result;
            }

            var random = new Random(SeedFor(file.Name));
            var set = FeatureSetFactory.Create(m_Options.Features);
            var synthesizer = new TrackerSynthesizer(m_Options.DeviceOffsets);
            var pose = new CanonicalPose(motion.Skeleton);
            cuts.Add(motion.FrameCount);
            int segmentStart = 0, segment = 0;
            foreach (int cut in cuts)
            {
                int start = segmentStart;
                segmentStart = cut;
                if (cut - start < 2)
                {
                    if (cut - start > 0) result.Issues.Add(TooShort(file.Name, start, cut, fileFrame, cut - start));
                    continue;
                }
                var piece = MotionEdits.Slice(motion, start, cut - start);
                var resampled = Math.Abs(piece.FrameRate - m_Options.FrameRate) < 1e-9
                    ? piece
                    : MotionResampler.Resample(piece, m_Options.FrameRate);
                if (resampled.FrameCount < m_Options.MinFrames)
                {
                    result.Issues.Add(TooShort(file.Name, start, cut, fileFrame, resampled.FrameCount));
                    continue;
                }
                AddVariants(result, piece, resampled, rig.Name, segment++, start + fileFrame, cut + fileFrame,
                    random, set, synthesizer, pose, pair);
            }
            if (result.Sequences.Count == 0)
            {
                Reject(result, $"{file.Path}: no stretch of the take is at least {m_Options.MinFrames} frames long " +
                    $"at {m_Options.FrameRate:0.##} Hz");
            }
            return result;
        }

        void Reject(FileResult result, string message)
        {
            result.Issues.Add(
                new DatasetIssue(result.File.Name, DatasetIssue.Rejected, -1, message, "skipped the file"));
            result.Rejected = true;
            result.Sequences.Clear();
        }

        DatasetIssue TooShort(string source, int start, int end, int fileFrame, int ticks) =>
            new DatasetIssue(source, DatasetIssue.TooShort, start + fileFrame,
                $"frames {start + fileFrame}-{end - 1 + fileFrame} make {ticks} tick(s) at " +
                $"{m_Options.FrameRate:0.##} Hz, fewer than {m_Options.MinFrames}",
                "dropped them");

        /// <summary>
        /// Lifts a take whose feet go below the floor so its lowest foot joint sits at y = 0 (data/README: Daz takes).
        /// </summary>
        void LiftAboveFloor(SkeletalMotion motion, FileResult result, int fileFrame)
        {
            var positions = new Vector3[motion.Skeleton.JointCount];
            var rotations = new Quaternion[motion.Skeleton.JointCount];
            float lowest = float.MaxValue;
            int lowestFrame = 0;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                ForwardKinematics.Compute(motion, f, positions, rotations);
                foreach (int j in s_FootJoints)
                {
                    if (positions[j].Y < lowest)
                    {
                        lowest = positions[j].Y;
                        lowestFrame = f;
                    }
                }
            }
            if (lowest < -m_Options.FloorTolerance)
            {
                MotionEdits.Lift(motion, -lowest);
                result.Issues.Add(new DatasetIssue(result.File.Name, DatasetIssue.BelowFloor, lowestFrame + fileFrame,
                    $"the feet go {-lowest * 100:0.0} cm below the floor", $"lifted the take {-lowest * 100:0.0} cm"));
            }
        }

        // source: the piece at its own rate; motion: the same at the model's rate (copy 0 and every copy at speed 1).
        void AddVariants(FileResult result, SkeletalMotion source, SkeletalMotion motion, string rig, int segment,
            int sourceStart, int sourceEnd, Random random, IFeatureSet set, TrackerSynthesizer synthesizer,
            CanonicalPose pose, AlignedPairs.Loaded pair = null)
        {
            var factors = new float[CanonicalSkeleton.JointCount];
            var shape = new float[CanonicalSkeleton.JointCount];
            for (int copy = 0; copy <= (pair == null ? m_Options.YawCopies : 0); copy++)
            {
                var variant = motion;
                double yaw = 0;
                float scale = 1, speed = 1;
                if (copy > 0)
                {
                    yaw = random.NextDouble() * 360;
                    scale = m_Options.ScaleMin + (float)random.NextDouble() * (m_Options.ScaleMax - m_Options.ScaleMin);
                    for (int j = 0; j < factors.Length; j++)
                    {
                        // One draw per bone, shared by its left and right instances.
                        int twin = CanonicalSkeleton.MirrorOf[j];
                        factors[j] = twin < j
                            ? factors[twin]
                            : 1 + m_Options.BoneScale * (float)(2 * random.NextDouble() - 1);
                    }
                    // Drawn only when asked for, so builds without new bodies keep their random stream.
                    if (m_Options.ArmSpanRange.HasValue || m_Options.HipHeightRange.HasValue)
                    {
                        var own = BodyProportions.FromRestPose(motion.Skeleton);
                        var body = new BodyProportions(Draw(m_Options.ArmSpanRange, own.ArmSpan, random),
                            Draw(m_Options.HipHeightRange, own.HipHeight, random));
                        body.Factors(motion.Skeleton, shape);
                        for (int j = 0; j < factors.Length; j++) factors[j] *= shape[j];
                    }
                    // Drawn only when the range is open, so builds without speed changes keep their random stream.
                    if (m_Options.SpeedMax > m_Options.SpeedMin)
                    {
                        float range = m_Options.SpeedMax - m_Options.SpeedMin;
                        speed = m_Options.SpeedMin + (float)random.NextDouble() * range;
                    }
                    else
                        speed = m_Options.SpeedMin;
                    var timed = speed == 1 ? motion : AtSpeed(source, speed);
                    // A copy too short for a window is left out; the take itself is kept.
                    if (timed.FrameCount < m_Options.MinFrames) continue;
                    variant = MotionEdits.Reshape(timed, (float)(yaw * Math.PI / 180), scale, factors);
                }
                // Drawn only when asked for, so builds without losses keep their random stream.
                var losses = copy > 0 && m_Options.DropoutsPerMinute > 0
                    ? TrackingLosses.Draw(variant.FrameCount, variant.FrameRate, m_Options.DropoutsPerMinute, random)
                    : null;
                var name = result.File.Name;
                var given = GivenProportions(variant.Skeleton, random);
                result.Sequences.Add(Encode(variant, name, rig, segment, sourceStart, sourceEnd, false,
                    yaw, scale, speed, losses, set, synthesizer, pose, pair, given));
                if (m_Options.Mirror && pair == null)
                {
                    result.Sequences.Add(Encode(MotionEdits.Mirror(variant), name, rig, segment, sourceStart, sourceEnd,
                        true, yaw, scale, speed, TrackingLosses.Mirror(losses), set, synthesizer, pose, null, given));
                }
            }
        }

        // The proportions the network is told for a sequence: its body's own, each left unknown (0) with its
        // probability, as at run time without a T-pose or a stated hip height. Drawn only when asked for.
        BodyProportions GivenProportions(Skeleton skeleton, Random random)
        {
            var own = BodyProportions.FromRestPose(skeleton);
            float arm = own.ArmSpan, hips = own.HipHeight;
            if (m_Options.UnknownArmSpan > 0 && random.NextDouble() < m_Options.UnknownArmSpan) arm = 0;
            if (m_Options.UnknownHipHeight > 0 && random.NextDouble() < m_Options.UnknownHipHeight) hips = 0;
            return new BodyProportions(arm, hips);
        }

        // A value uniform in the range, or the body's own where no range is given.
        static float Draw((float Min, float Max)? range, float own, Random random) =>
            range.HasValue ? range.Value.Min + (float)random.NextDouble() * (range.Value.Max - range.Value.Min) : own;

        /// <summary>
        /// The take played <paramref name="speed"/> times as fast, at the model's rate: sampled every speed / rate
        /// seconds of capture.
        /// </summary>
        SkeletalMotion AtSpeed(SkeletalMotion source, float speed)
        {
            var sampled = MotionResampler.Resample(source, m_Options.FrameRate / speed);
            return new SkeletalMotion(sampled.Skeleton, m_Options.FrameRate, sampled.FrameCount,
                sampled.LocalPositions, sampled.LocalRotations);
        }

        Sequence Encode(SkeletalMotion motion, string source, string rig, int segment, int sourceStart, int sourceEnd,
            bool mirrored, double yaw, float scale, float speed, byte[] losses, IFeatureSet set,
            TrackerSynthesizer synthesizer, CanonicalPose pose, AlignedPairs.Loaded pair = null,
            BodyProportions? given = null)
        {
            int frames = motion.FrameCount, inputs = set.InputSize, outputs = set.OutputSize;
            var sequence = new Sequence
            {
                Source = source,
                Rig = rig,
                Segment = segment,
                SourceStart = sourceStart,
                SourceEnd = sourceEnd,
                Length = frames,
                BodySize = BodySize.FromRestPose(motion.Skeleton),
                Proportions = BodyProportions.FromRestPose(motion.Skeleton),
                Mirrored = mirrored,
                YawDegrees = yaw,
                Scale = scale,
                Speed = speed,
                Dropouts = TrackingLosses.Count(losses),
                Inputs = new float[frames * inputs],
                Targets = new float[frames * outputs],
                Body = BodyRow(motion.Skeleton),
            };
            if (pair != null)
            {
                sequence.BodySize = pair.Encode(motion, sourceStart, set, pose, sequence.Inputs, sequence.Targets);
                if (set.HasContacts) WriteContactLabels(motion, set, sequence.Targets);
            }
            else EncodeMotion(motion, set, synthesizer, pose, sequence.Inputs, sequence.Targets, losses, given);
            sequence.Given = set.Proportions;
            return sequence;
        }

        /// <summary>
        /// Inputs and targets of every frame of a canonical motion (rows of <c>set.InputSize</c> and
        /// <c>set.OutputSize</c>), with the body size from its rest pose: exactly what a model sees at run time, tick
        /// by tick from a reset.
        /// </summary>
        /// <param name="motion">Canonical motion at the model's rate.</param>
        /// <param name="set">The feature configuration (reset and given the body size here).</param>
        /// <param name="synthesizer">Makes the tracker poses of each frame by FK.</param>
        /// <param name="pose">A pose on <paramref name="motion"/>'s skeleton, reused for every frame.</param>
        /// <param name="inputs">Receives frames x <c>set.InputSize</c> floats.</param>
        /// <param name="targets">Receives frames x <c>set.OutputSize</c> floats.</param>
        /// <param name="losses">
        /// Per frame, a bit (1 &lt;&lt; device) for each device reported lost then, or null; the inputs of such a take
        /// go through the runtime's <see cref="TrackerInputGuard"/>, as they would at run time.
        /// </param>
        /// <param name="given">The proportions the network is told (0: unknown); null: the rest pose's.</param>
        public static void EncodeMotion(SkeletalMotion motion, IFeatureSet set, TrackerSynthesizer synthesizer,
            CanonicalPose pose, float[] inputs, float[] targets, byte[] losses = null, BodyProportions? given = null)
        {
            int ni = set.InputSize, no = set.OutputSize;
            set.Reset();
            set.BodySize = BodySize.FromRestPose(motion.Skeleton);
            set.Proportions = given ?? BodyProportions.FromRestPose(motion.Skeleton);
            var guard = losses != null ? new TrackerInputGuard(set.BodySize) : null;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                pose.SetFromMotion(motion, f);
                double time = f / motion.FrameRate;
                var frame = synthesizer.FromCanonicalPose(time, pose.GlobalPositions, pose.GlobalRotations);
                if (guard != null)
                {
                    for (int d = 0; d < 3; d++)
                        if ((losses[f] & (1 << d)) != 0)
                        {
                            var lost = frame[(TrackerDevice)d];
                            lost.IsTracked = false;
                            frame[(TrackerDevice)d] = lost;
                        }
                    guard.Apply(frame, out frame, out _);
                }
                set.EncodeInput(frame, inputs.AsSpan(f * ni, ni));
                set.EncodeTarget(pose, targets.AsSpan(f * no, no));
            }
            if (set.HasContacts) WriteContactLabels(motion, set, targets);
        }

        /// <summary>
        /// The contact targets of a layout with contact logits: 1 where <see cref="FootContactLabels"/> finds the
        /// joint planted in the motion, else 0, in the output columns of kind <c>contactLogit</c> (in their order).
        /// </summary>
        static void WriteContactLabels(SkeletalMotion motion, IFeatureSet set, float[] targets)
        {
            var labels = FootContactLabels.Label(motion, FootContactLabelSettings.Default);
            int no = set.OutputSize, joint = 0;
            foreach (var field in set.Outputs)
            {
                if (field.Kind != "contactLogit") continue;
                if (joint >= FootContactLabels.JointCount)
                    throw new InvalidOperationException($"the {set.Name} layout has more contact outputs than " +
                        $"the {FootContactLabels.JointCount} labelled foot joints");
                for (int f = 0; f < motion.FrameCount; f++)
                    targets[f * no + field.Offset] = labels[f * FootContactLabels.JointCount + joint];
                joint++;
            }
        }

        static float[] BodyRow(Skeleton skeleton)
        {
            float size = BodySize.FromRestPose(skeleton);
            var row = new float[3 * skeleton.JointCount];
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                row[3 * j] = skeleton.RestOffsets[j].X / size;
                row[3 * j + 1] = skeleton.RestOffsets[j].Y / size;
                row[3 * j + 2] = skeleton.RestOffsets[j].Z / size;
            }
            return row;
        }

        long Write(FileResult[] results)
        {
            var output = m_Options.Output ?? throw new ArgumentException("no output folder given");
            Directory.CreateDirectory(output);
            long start = 0;
            var sequences = new List<Sequence>();
            var xPath = Path.Combine(output, InputsFile);
            var yPath = Path.Combine(output, TargetsFile);
            var bodiesPath = Path.Combine(output, BodiesFile);
            using (var x = new NpyWriter(xPath, m_Layout.InputSize))
            using (var y = new NpyWriter(yPath, m_Layout.OutputSize))
            using (var bodies = new NpyWriter(bodiesPath, 3 * CanonicalSkeleton.JointCount))
            {
                foreach (var file in results)
                {
                    foreach (var s in file.Sequences)
                    {
                        s.Start = start;
                        start += s.Length;
                        x.WriteRows(s.Inputs);
                        y.WriteRows(s.Targets);
                        bodies.WriteRows(s.Body);
                        s.Inputs = s.Targets = s.Body = null; // written: let the memory go
                        sequences.Add(s);
                    }
                }
            }
            var description = Describe(results, sequences, start);
            var jsonPath = Path.Combine(output, DescriptionFile);
            description.WriteFile(jsonPath);
            return new FileInfo(xPath).Length + new FileInfo(yPath).Length + new FileInfo(bodiesPath).Length
                + new FileInfo(jsonPath).Length;
        }

        JsonValue Describe(FileResult[] results, List<Sequence> sequences, long rows)
        {
            var used = results.Where(r => !r.Rejected && r.Sequences.Count > 0).ToList();
            var skeletons = new List<Skeleton>();
            foreach (var r in used)
            {
                skeletons.Add(r.Skeleton);
                if (m_Options.Mirror) skeletons.Add(MirroredSkeleton(r.Skeleton));
            }
            var reference = ReferenceSkeleton.Mean(skeletons);
            float meanBodySize = used.Count == 0 ? 1 : used.Average(r => BodySize.FromRestPose(r.Skeleton));

            var sources = JsonValue.NewArray();
            foreach (var r in used)
            {
                var body = BodyProportions.FromRestPose(r.Skeleton);
                sources.Add(JsonValue.NewObject()
                    .Set("source", r.File.Name)
                    .Set("rig", r.Rig)
                    .Set("sourceFrameRate", r.SourceFrameRate)
                    .Set("sourceFrames", r.SourceFrames)
                    .Set("bodySize", BodySize.FromRestPose(r.Skeleton))
                    .Set("armSpan", body.ArmSpan)
                    .Set("hipHeight", body.HipHeight)
                    .Set("sequences", r.Sequences.Count)
                    .Set("frames", r.Rows));
            }

            var list = JsonValue.NewArray();
            foreach (var s in sequences)
                list.Add(JsonValue.NewObject()
                    .Set("source", s.Source)
                    .Set("rig", s.Rig)
                    .Set("segment", s.Segment)
                    .Set("sourceFrames", JsonValue.FromInts(new[] { s.SourceStart, s.SourceEnd }))
                    .Set("start", (double)s.Start)
                    .Set("length", s.Length)
                    .Set("bodySize", s.BodySize)
                    .Set("armSpan", s.Proportions.ArmSpan)
                    .Set("hipHeight", s.Proportions.HipHeight)
                    .Set("given", JsonValue.FromFloats(new[] { s.Given.ArmSpan, s.Given.HipHeight }))
                    .Set("mirrored", s.Mirrored)
                    .Set("yawDegrees", Math.Round(s.YawDegrees, 3))
                    .Set("scale", s.Scale)
                    .Set("speed", s.Speed)
                    .Set("dropouts", s.Dropouts));

            var issues = JsonValue.NewArray();
            foreach (var r in results)
                foreach (var i in r.Issues)
                    issues.Add(i.ToJson());

            var description = JsonValue.NewObject()
                .Set("formatVersion", FormatVersion)
                .Set("frameRate", m_Options.FrameRate)
                .Set("inputSize", m_Layout.InputSize)
                .Set("outputSize", m_Layout.OutputSize)
                .Set("frames", (double)rows)
                .Set("features", m_Layout.Describe())
                .Set("skeleton", ReferenceSkeleton.ToJson(reference, meanBodySize))
                .Set("trackers", JsonValue.NewObject()
                    .Set("synthesis",
                        "forward kinematics of Head, LeftHand and RightHand, moved by the device offsets" +
                        (m_Options.Pairs.Count > 0 ? "; aligned pairs (sources REC=TAKE): the recorded devices, " +
                            "through the TrackerInputGuard, the header calibration's offsets taken off" : ""))
                    .Set("deviceOffsets", m_Options.DeviceOffsets.ToJson()))
                .Set("augmentation", JsonValue.NewObject()
                    .Set("mirror", m_Options.Mirror)
                    .Set("yawCopies", m_Options.YawCopies)
                    .Set("seed", m_Options.Seed)
                    .Set("copies", "each yaw copy: root yaw uniform in [0, 360) degrees, overall scale uniform " +
                        "in scale, every bone length times 1 +- boneScale (left and right alike), playback speed " +
                        "uniform in speed; copy 0 is the take itself")
                    .Set("scale", JsonValue.FromFloats(new[] { m_Options.ScaleMin, m_Options.ScaleMax }))
                    .Set("speed", JsonValue.FromFloats(new[] { m_Options.SpeedMin, m_Options.SpeedMax }))
                    .Set("dropoutsPerMinute", m_Options.DropoutsPerMinute)
                    .Set("boneScale", m_Options.BoneScale)
                    .Set("armSpan", RangeJson(m_Options.ArmSpanRange))
                    .Set("hipHeight", RangeJson(m_Options.HipHeightRange))
                    .Set("unknownArmSpan", m_Options.UnknownArmSpan)
                    .Set("unknownHipHeight", m_Options.UnknownHipHeight)
                    .Set("bodies", "with armSpan or hipHeight ranges, each yaw copy is first reshaped to proportions " +
                        "uniform in them (head heights; the take's own where none is given): upper arms and forearms " +
                        "to the arm span, thighs and shins to the hip height, the spine keeping the head height " +
                        "(BodyProportions.Factors); boneScale then varies each bone")
                    .Set("online", "x/z translation is left to the trainer (features.worldXZ)"))
                .Set("repairs", JsonValue.NewObject()
                    .Set("rootJumpSpeed", m_Options.JumpSpeed)
                    .Set("maxSpikeSeconds", RootJumps.MaxSpikeSeconds)
                    .Set("floorTolerance", m_Options.FloorTolerance)
                    .Set("minFrames", m_Options.MinFrames))
                .Set("sources", sources)
                .Set("sequences", list)
                .Set("files", JsonValue.NewObject().Set("x", InputsFile).Set("y", TargetsFile)
                    .Set("bodies", BodiesFile))
                .Set("contacts", JsonValue.NewObject()
                    .Set("labels", "contactLogit targets: 1 where FootContactLabels finds the joint planted (height " +
                        "over its local support and speed, relative to body size, with hysteresis and a minimum " +
                        "duration), else 0")
                    .Set("heightBand", FootContactLabelSettings.Default.HeightBand)
                    .Set("speed", FootContactLabelSettings.Default.Speed)
                    .Set("releaseFactor", FootContactLabelSettings.Default.ReleaseFactor)
                    .Set("minContactSeconds", FootContactLabelSettings.Default.MinContactSeconds))
                .Set("issues", issues)
                .Set("builder", JsonValue.NewObject()
                    .Set("tool", "temporalik " + typeof(DatasetBuilder).Assembly.GetName().Version)
                    .Set("command", m_Options.CommandLine ?? ""));
            if (OutputPositionMap.Supports(m_Layout)) description.Set("positionMap", DescribePositionMap(reference));
            return description;
        }

        // The reference skeleton's linear map from outputs to joint positions (OutputPositionMap), sparse: a training
        // loss scores positions with it, so Python needs no kinematics.
        JsonValue DescribePositionMap(Skeleton reference)
        {
            // The reference has body size 1 already (ReferenceSkeleton.Mean); dividing by its own size keeps that
            // exact.
            var map = OutputPositionMap.Create(m_Layout, reference, BodySize.FromRestPose(reference));
            int width = OutputPositionMap.ExtendedSize(m_Layout);
            var rows = new List<int>();
            var columns = new List<int>();
            var values = new List<float>();
            for (int i = 0; i < map.Length; i++)
            {
                if (map[i] == 0) continue;
                rows.Add(i / width);
                columns.Add(i % width);
                values.Add(map[i]);
            }
            return JsonValue.NewObject()
                .Set("meaning", "joint positions in the heading frame, in body sizes (x, y, z of each skeleton " +
                    "joint in order) = map . extended output")
                .Set("extended", "the output with each rotation6d block made orthonormal (Gram-Schmidt), then " +
                    "c = a x b of each rotation6d block in output order")
                .Set("shape", JsonValue.FromInts(new[] { OutputPositionMap.RowCount, width }))
                .Set("rows", JsonValue.FromInts(rows.ToArray()))
                .Set("columns", JsonValue.FromInts(columns.ToArray()))
                .Set("values", JsonValue.FromFloats(values.ToArray()));
        }

        static JsonValue RangeJson((float Min, float Max)? range) =>
            range.HasValue ? JsonValue.FromFloats(new[] { range.Value.Min, range.Value.Max }) : JsonValue.Null();

        static Skeleton MirroredSkeleton(Skeleton skeleton)
        {
            var offsets = new Vector3[skeleton.JointCount];
            for (int j = 0; j < offsets.Length; j++)
            {
                var o = skeleton.RestOffsets[CanonicalSkeleton.MirrorOf[j]];
                offsets[j] = new Vector3(-o.X, o.Y, o.Z);
            }
            return new Skeleton(skeleton.JointNames, skeleton.Parents, offsets);
        }

        // A seed per file from the run's seed and the file's name (FNV-1a), so results do not depend on the schedule.
        int SeedFor(string name)
        {
            uint hash = 2166136261;
            foreach (char c in name)
            {
                hash ^= c;
                hash *= 16777619;
            }
            hash ^= (uint)m_Options.Seed * 2654435761u;
            return (int)(hash & 0x7FFFFFFF);
        }
    }
}
