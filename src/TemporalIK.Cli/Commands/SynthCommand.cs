using System;
using System.CommandLine;
using System.IO;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// <c>temporalik synth BVH -o rec.csv</c>: a tracker recording (DESIGN.md CSV) synthesised from mocap.
    /// </summary>
    public static partial class SynthCommand
    {
        public static Command Create()
        {
            var bvh = new Argument<string>("bvh") { Description = "BVH file of a known rig (CMU, CMU Daz, ACCAD)" };
            var output = new Option<string>("--output", "-o")
            {
                Description = "CSV recording to write",
                Required = true,
            };
            var fps = new Option<double?>("--fps")
            {
                Description = "Resample to this rate in Hz (default: the file's own)",
            };
            var offsets = new Option<string>("--device-offsets")
            {
                Description = "JSON file of device offsets from the Head/LeftHand/RightHand joints (default: none)",
            };
            var cmd = new Command("synth",
                "Synthesise a tracker recording (head and hands) from motion capture by forward kinematics.");
            cmd.Arguments.Add(bvh);
            cmd.Options.Add(output);
            cmd.Options.Add(fps);
            cmd.Options.Add(offsets);
            var simulation = new SimulationOptions(cmd);
            cmd.SetAction(parse =>
            {
                try
                {
                    if (simulation.Requested(parse))
                        return simulation.Run(parse, parse.GetValue(bvh), parse.GetValue(fps), parse.GetValue(offsets),
                            parse.GetValue(output));
                    var document = BvhReader.Read(parse.GetValue(bvh));
                    var motion = CanonicalMotionLoader.Load(document, out var rig);
                    var rate = parse.GetValue(fps);
                    if (rate.HasValue) motion = MotionResampler.Resample(motion, rate.Value);
                    var path = parse.GetValue(offsets);
                    var synthesizer = new TrackerSynthesizer(path == null ? null : DeviceOffsets.ReadFile(path));
                    var recording = synthesizer.Synthesize(motion);
                    var target = parse.GetValue(output);
                    var folder = Path.GetDirectoryName(Path.GetFullPath(target));
                    if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
                    recording.Write(target);
                    Console.WriteLine(
                        $"{target}: {recording.Count} samples, {recording.Duration:0.00} s at " +
                        $"{motion.FrameRate:0.##} Hz from {rig.Name} rig");
                    return 0;
                }
                catch (Exception e) when (e is BvhException || e is ArgumentException || e is IOException
                    || e is JsonFormatException)
                {
                    Console.Error.WriteLine("error: " + e.Message);
                    return 2;
                }
            });
            return cmd;
        }
    }
}
