using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Numerics;
using TemporalIK.Core.Tracking;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Cli.Commands
{
    public static partial class SynthCommand
    {
        /// <summary>
        /// The options of <c>synth</c> that make the recording as real devices worn during the take would
        /// (<see cref="RecordingSimulator"/>): a clock of its own, drift, dropped stretches, noise, another tracking
        /// space. Any of them given, the recording is simulated instead of synthesised frame by frame.
        /// </summary>
        sealed class SimulationOptions
        {
            readonly Option<double?> m_Start = new Option<double?>("--start")
            {
                Description = "Simulate: take time of the first sample, seconds",
            };
            readonly Option<double?> m_Duration = new Option<double?>("--duration")
            {
                Description = "Simulate: seconds of take recorded (default: to its end)",
            };
            readonly Option<double?> m_ClockStart = new Option<double?>("--clock-start")
            {
                Description = "Simulate: the recording clock's reading at the first sample, seconds",
            };
            readonly Option<double?> m_ClockPpm = new Option<double?>("--clock-ppm")
            {
                Description = "Simulate: how fast the recording clock runs, parts per million (positive: fast)",
            };
            readonly Option<string[]> m_Drops = new Option<string[]>("--drop")
            {
                Description = "Simulate: AT:SECONDS, a stretch lost AT seconds after the start with the clock " +
                              "stopped (repeatable)",
            };
            readonly Option<double?> m_Noise = new Option<double?>("--noise")
            {
                Description = "Simulate: position noise per axis, millimetres (standard deviation)",
            };
            readonly Option<double?> m_RotationNoise = new Option<double?>("--rotation-noise")
            {
                Description = "Simulate: rotation noise, degrees (standard deviation)",
            };
            readonly Option<double?> m_SpaceYaw = new Option<double?>("--space-yaw")
            {
                Description = "Simulate: turn of the tracking space against the mocap's about +Y, degrees",
            };
            readonly Option<string> m_SpaceMove = new Option<string>("--space-move")
            {
                Description = "Simulate: X:Z, move of the tracking space against the mocap's on the floor, metres",
            };
            readonly Option<bool> m_Calibration = new Option<bool>("--record-calibration")
            {
                Description = "Simulate: write a header whose calibration holds the device offsets",
            };
            readonly Option<int> m_Seed = new Option<int>("--seed")
            {
                Description = "Simulate: seed of the noise", DefaultValueFactory = _ => 1,
            };

            public SimulationOptions(Command command)
            {
                foreach (var o in new Option[]
                         {
                             m_Start, m_Duration, m_ClockStart, m_ClockPpm, m_Drops, m_Noise, m_RotationNoise,
                             m_SpaceYaw, m_SpaceMove, m_Calibration, m_Seed,
                         })
                    command.Options.Add(o);
            }

            public bool Requested(ParseResult parse) =>
                parse.GetValue(m_Start) != null || parse.GetValue(m_Duration) != null ||
                parse.GetValue(m_ClockStart) != null || parse.GetValue(m_ClockPpm) != null ||
                (parse.GetValue(m_Drops)?.Length ?? 0) > 0 || parse.GetValue(m_Noise) != null ||
                parse.GetValue(m_RotationNoise) != null || parse.GetValue(m_SpaceYaw) != null ||
                parse.GetValue(m_SpaceMove) != null || parse.GetValue(m_Calibration);

            public int Run(ParseResult parse, string bvh, double? fps, string offsetsPath, string output)
            {
                var take = MocapTake.Load(bvh);
                var simulation = new RecordingSimulation
                {
                    Rate = fps ?? take.FrameRate,
                    Start = parse.GetValue(m_Start) ?? take.TimeOf(0),
                    Duration = parse.GetValue(m_Duration) ?? double.PositiveInfinity,
                    ClockStart = parse.GetValue(m_ClockStart) ?? 0,
                    ClockPpm = parse.GetValue(m_ClockPpm) ?? 0,
                    PositionNoise = (parse.GetValue(m_Noise) ?? 0) / 1000,
                    RotationNoiseDegrees = parse.GetValue(m_RotationNoise) ?? 0,
                    SpaceYawDegrees = parse.GetValue(m_SpaceYaw) ?? 0,
                    SpaceMove = Move(parse.GetValue(m_SpaceMove)),
                    Offsets = offsetsPath == null ? DeviceOffsets.Identity : DeviceOffsets.ReadFile(offsetsPath),
                    RecordCalibration = parse.GetValue(m_Calibration),
                    Seed = parse.GetValue(m_Seed),
                };
                foreach (var drop in parse.GetValue(m_Drops) ?? Array.Empty<string>())
                    simulation.Drops.Add(ColonPair.Parse(drop, "--drop", "AT:SECONDS, e.g. 20.5:1"));
                var recording = RecordingSimulator.Simulate(take, simulation);
                var folder = Path.GetDirectoryName(Path.GetFullPath(output));
                if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
                recording.Write(output);
                var drops = simulation.Drops.Count == 0 ? "none"
                    : string.Join(", ", simulation.Drops.Select(d => $"{d.Seconds:0.###} s at {d.At:0.###} s"));
                parse.InvocationConfiguration.Output.WriteLine(
                    $"{output}: {recording.Count} samples, {recording.Duration:0.00} s at {simulation.Rate:0.##} Hz " +
                    $"simulated from {take.Rig.Name} rig: first sample at take time {simulation.Start:0.######} s " +
                    $"stamped {simulation.ClockStart:0.######} s (offset " +
                    $"{simulation.Start - simulation.ClockStart:0.######} s), clock {simulation.ClockPpm:0.#} ppm, " +
                    $"drops {drops}, noise {simulation.PositionNoise * 1000:0.##} mm / " +
                    $"{simulation.RotationNoiseDegrees:0.##} deg");
                return 0;
            }

            static Vector3 Move(string text)
            {
                if (text == null) return Vector3.Zero;
                var (x, z) = ColonPair.Parse(text, "--space-move", "X:Z in metres, e.g. 0.8:-1.5");
                return new Vector3((float)x, 0, (float)z);
            }

        }
    }
}
