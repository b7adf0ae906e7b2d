using System;
using System.Collections.Generic;
using TemporalIK.Core.Features;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Datasets
{
    /// <summary>What <see cref="DatasetBuilder"/> reads, how it augments, and where it writes.</summary>
    public sealed class DatasetOptions
    {
        /// <summary>Mocap files or folders (searched recursively for *.bvh and *.amc; see
        /// <see cref="TemporalIK.Core.Acclaim.MocapFiles"/>).</summary>
        public IReadOnlyList<string> Inputs { get; set; } = Array.Empty<string>();

        /// <summary>
        /// Aligned (recording, take) pairs whose inputs come from the recorded devices (<see cref="AlignedPairs"/>).
        /// </summary>
        public IReadOnlyList<RecordingPair> Pairs { get; set; } = Array.Empty<RecordingPair>();

        /// <summary>Output folder for x.npy, y.npy and dataset.json.</summary>
        public string Output { get; set; }

        /// <summary>The model's tick rate in Hz.</summary>
        public double FrameRate { get; set; } = 50;

        /// <summary>Also add the left/right mirror image of every sequence.</summary>
        public bool Mirror { get; set; }

        /// <summary>Extra copies of each take, each with a random root yaw and body (scale, bone lengths).</summary>
        public int YawCopies { get; set; }

        /// <summary>Seed of the augmentation; each file draws from its own stream made of this and its name.</summary>
        public int Seed { get; set; } = 1;

        /// <summary>Feature configuration name (<see cref="FeatureSetFactory.Names"/>).</summary>
        public string Features { get; set; } = FeatureSetFactory.DefaultName;

        /// <summary>Where the devices sit on the Head, LeftHand and RightHand joints, for synthesis.</summary>
        public DeviceOffsets DeviceOffsets { get; set; } = DeviceOffsets.Identity;

        /// <summary>Smallest overall body scale of yaw copies.</summary>
        public float ScaleMin { get; set; } = 0.85f;

        /// <summary>Largest overall body scale of yaw copies.</summary>
        public float ScaleMax { get; set; } = 1.15f;

        /// <summary>
        /// Slowest playback speed of yaw copies (1 = as captured; 1.2 plays a take 20 % faster, in fewer ticks).
        /// </summary>
        public float SpeedMin { get; set; } = 1;

        /// <summary>Fastest playback speed of yaw copies.</summary>
        public float SpeedMax { get; set; } = 1;

        /// <summary>
        /// Tracking losses per minute in each yaw copy (0: none): a device, or now and then all three, reports lost for
        /// 0.1-1.5 s, and the inputs are what the runtime's <c>TrackerInputGuard</c> feeds then (extrapolated, then
        /// held), while the targets stay the true pose: the network learns to carry on through a loss and to settle
        /// after it.
        /// </summary>
        public float DropoutsPerMinute { get; set; }

        /// <summary>Largest relative change of one bone's length in yaw copies (left and right alike).</summary>
        public float BoneScale { get; set; } = 0.05f;

        /// <summary>
        /// Arm spans (wrist to wrist in a T-pose, in head heights) that yaw copies' bodies are reshaped to, uniform in
        /// the range; null keeps each take's own (<see cref="TemporalIK.Core.Features.BodyProportions"/>).
        /// </summary>
        public (float Min, float Max)? ArmSpanRange { get; set; }

        /// <summary>Hip heights (head heights) that yaw copies' bodies are reshaped to; null keeps each take's own.
        /// </summary>
        public (float Min, float Max)? HipHeightRange { get; set; }

        /// <summary>
        /// Probability that a sequence's inputs leave the arm span unknown (0), as for a wearer without a T-pose, so
        /// the network learns to do without it.
        /// </summary>
        public float UnknownArmSpan { get; set; }

        /// <summary>
        /// Probability that a sequence's inputs leave the hip height unknown (0), as for most wearers (a T-pose does
        /// not show it).
        /// </summary>
        public float UnknownHipHeight { get; set; }

        /// <summary>Write nothing when any file cannot be used.</summary>
        public bool Strict { get; set; }

        /// <summary>
        /// Sequences shorter than this many ticks are dropped (a training window never crosses sequences).
        /// </summary>
        public int MinFrames { get; set; } = 32;

        /// <summary>Files processed at once.</summary>
        public int Jobs { get; set; } = Environment.ProcessorCount;

        /// <summary>
        /// Root speed (m/s) above which a single-frame move counts as a glitch (if its neighbours are much slower).
        /// </summary>
        public double JumpSpeed { get; set; } = 7;

        /// <summary>Feet lower than this below the floor (m) lift the take.</summary>
        public float FloorTolerance { get; set; } = 0.03f;

        /// <summary>The command line (or any note of how the build was asked for), recorded in dataset.json.</summary>
        public string CommandLine { get; set; }
    }
}
