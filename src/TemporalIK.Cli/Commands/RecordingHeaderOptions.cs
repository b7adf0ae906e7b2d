using System;
using System.CommandLine;
using System.Globalization;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// The options that fill a recording's header (<see cref="TrackerRecordingHeader"/>) from the command line: the
    /// take label, the model rate, and the calibration taken before recording (body size, arm span, device offsets).
    /// </summary>
    public sealed class RecordingHeaderOptions
    {
        readonly Option<string> m_Take = new Option<string>("--take")
        {
            Description = "Free-form label of the take, written in the recording's header.",
        };

        readonly Option<double> m_ModelRate = new Option<double>("--model-rate")
        {
            Description = "Tick rate of the model the recording is for, Hz (written in the header).",
            DefaultValueFactory = _ => 50,
        };

        readonly Option<float?> m_BodySize = new Option<float?>("--body-size")
        {
            Description = "Calibration taken before recording: the wearer's standing head height, metres (with it, " +
                          "the header carries a calibration).",
        };

        readonly Option<float> m_ArmSpan = new Option<float>("--arm-span")
        {
            Description = "Calibration: wrist-to-wrist distance in the T-pose, metres (0: unknown).",
        };

        readonly Option<string> m_Offsets = new Option<string>("--device-offsets")
        {
            Description = "Calibration: JSON file of the device offsets on their joints (default: none).",
        };

        /// <summary>Adds the options to <paramref name="command"/>.</summary>
        public void AddTo(Command command)
        {
            command.Options.Add(m_Take);
            command.Options.Add(m_ModelRate);
            command.Options.Add(m_BodySize);
            command.Options.Add(m_ArmSpan);
            command.Options.Add(m_Offsets);
        }

        /// <summary>
        /// The header as parsed, started now, for devices read through the HID report layout
        /// <paramref name="layoutName"/>; the display rate is left for the recording to measure.
        /// </summary>
        public TrackerRecordingHeader Read(ParseResult parse, string layoutName)
        {
            double modelRate = parse.GetValue(m_ModelRate);
            if (!(modelRate > 0) || double.IsInfinity(modelRate))
                throw new ArgumentException($"--model-rate must be a positive number of Hz, found {modelRate}");
            var offsetsPath = parse.GetValue(m_Offsets);
            var bodySize = parse.GetValue(m_BodySize);
            if (bodySize == null && (offsetsPath != null || parse.GetValue(m_ArmSpan) != 0))
                throw new ArgumentException("--device-offsets and --arm-span describe a calibration: give its " +
                                            "--body-size (standing head height, metres) too");
            var device = new RecordedDevice
            {
                Name = "HID tracker, layout " + (string.IsNullOrEmpty(layoutName) ? "(unnamed)" : layoutName),
                Tracking = "the layout's tracked flags, or finite values",
            };
            var header = new TrackerRecordingHeader
            {
                Take = parse.GetValue(m_Take) ?? "",
                StartedAt = DateTime.UtcNow.ToString("yyyy-MM-dd'T'HH:mm:ss'Z'", CultureInfo.InvariantCulture),
                ModelRate = modelRate,
                Head = device,
                LeftHand = device,
                RightHand = device,
            };
            if (bodySize is float size)
            {
                try
                {
                    header.Calibration = new RecordedCalibration(size, parse.GetValue(m_ArmSpan),
                        offsetsPath == null ? null : DeviceOffsets.ReadFile(offsetsPath));
                }
                catch (ArgumentOutOfRangeException e)
                {
                    throw new ArgumentException("--body-size/--arm-span: " + e.Message.Split('\n')[0]);
                }
            }
            return header;
        }
    }
}
