using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// What a tracker recording carries besides its samples, for alignment and training: a free-form take label, when
    /// it started, the display and model rates, each device's name and how its tracked flags were obtained, and the
    /// calibration taken before it. Written above the CSV columns as a block of lines starting with <c>#</c>: the
    /// line <c># temporalik-recording 1</c>, then a JSON object, one line of it per <c>#</c> line (see
    /// <see cref="TrackerRecording"/>).
    /// </summary>
    /// <remarks>
    /// JSON members, all optional: <c>take</c> (string), <c>startedAt</c> (UTC, ISO 8601), <c>displayRate</c> and
    /// <c>modelRate</c> (Hz; 0 or absent: unknown), <c>devices</c> (<c>head</c>, <c>leftHand</c>, <c>rightHand</c>,
    /// each a <see cref="RecordedDevice"/>), <c>calibration</c> (a <see cref="RecordedCalibration"/>). Any other member
    /// is an error: a newer format says so by its version number.
    /// </remarks>
    public sealed class TrackerRecordingHeader
    {
        /// <summary>The header format this version writes and reads.</summary>
        public const int FormatVersion = 1;

        /// <summary>The first line of a header block, before the version number.</summary>
        public const string Magic = "# temporalik-recording";

        static readonly string[] s_DeviceKeys = { "head", "leftHand", "rightHand" };
        static readonly string[] s_Members =
        {
            "take", "startedAt", "displayRate", "modelRate", "devices", "calibration",
        };

        /// <summary>A free-form label of the take (what was recorded, by whom, which mocap take goes with
        /// it).</summary>
        public string Take { get; set; } = "";

        /// <summary>When recording started (UTC, ISO 8601), or empty.</summary>
        public string StartedAt { get; set; } = "";

        /// <summary>
        /// The rate samples came at, Hz (a headset's display rate; a HID tracker's report rate), 0 when unknown.
        /// </summary>
        public double DisplayRate { get; set; }

        /// <summary>The tick rate of the model the recording was made for, Hz, 0 when unknown.</summary>
        public double ModelRate { get; set; }

        /// <summary>The headset.</summary>
        public RecordedDevice Head { get; set; } = new RecordedDevice();

        /// <summary>The left controller.</summary>
        public RecordedDevice LeftHand { get; set; } = new RecordedDevice();

        /// <summary>The right controller.</summary>
        public RecordedDevice RightHand { get; set; } = new RecordedDevice();

        /// <summary>The calibration in force while recording, or null when there was none.</summary>
        public RecordedCalibration Calibration { get; set; }

        /// <summary>What the header says about <paramref name="device"/>.</summary>
        public RecordedDevice this[TrackerDevice device]
        {
            get => device == TrackerDevice.Head ? Head : device == TrackerDevice.LeftHand ? LeftHand : RightHand;
            set
            {
                var v = value ?? new RecordedDevice();
                if (device == TrackerDevice.Head) Head = v;
                else if (device == TrackerDevice.LeftHand) LeftHand = v;
                else RightHand = v;
            }
        }

        /// <summary>A copy (devices copied; the calibration is immutable and shared).</summary>
        public TrackerRecordingHeader Clone()
        {
            var copy = (TrackerRecordingHeader)MemberwiseClone();
            for (int d = 0; d < 3; d++)
            {
                var device = this[(TrackerDevice)d];
                copy[(TrackerDevice)d] = new RecordedDevice { Name = device.Name, Tracking = device.Tracking };
            }
            return copy;
        }

        /// <summary>The JSON object of the header block (members in the documented order, unknown ones left
        /// out).</summary>
        public JsonValue ToJson()
        {
            var json = JsonValue.NewObject();
            if (!string.IsNullOrEmpty(Take)) json.Set("take", Take);
            if (!string.IsNullOrEmpty(StartedAt)) json.Set("startedAt", StartedAt);
            if (DisplayRate > 0) json.Set("displayRate", DisplayRate);
            if (ModelRate > 0) json.Set("modelRate", ModelRate);
            var devices = JsonValue.NewObject();
            for (int d = 0; d < 3; d++)
                if (!this[(TrackerDevice)d].IsEmpty) devices.Set(s_DeviceKeys[d], this[(TrackerDevice)d].ToJson());
            if (devices.Count > 0) json.Set("devices", devices);
            if (Calibration != null) json.Set("calibration", Calibration.ToJson());
            return json;
        }

        /// <summary>Reads the JSON object of a header block; errors name the file, line and column.</summary>
        public static TrackerRecordingHeader FromJson(JsonValue json)
        {
            if (json.Kind != JsonKind.Object) throw json.Error("expected a JSON object after the header line");
            var header = new TrackerRecordingHeader();
            foreach (var member in json.Members)
            {
                var value = member.Value;
                switch (member.Key)
                {
                    case "take": header.Take = Text(value, "take"); break;
                    case "startedAt": header.StartedAt = Text(value, "startedAt"); break;
                    case "displayRate": header.DisplayRate = Rate(value, "displayRate"); break;
                    case "modelRate": header.ModelRate = Rate(value, "modelRate"); break;
                    case "calibration": header.Calibration = RecordedCalibration.FromJson(value); break;
                    case "devices":
                        if (value.Kind != JsonKind.Object)
                            throw value.Error("devices: expected an object with \"head\", \"leftHand\", \"rightHand\"");
                        foreach (var device in value.Members)
                        {
                            int d = Array.IndexOf(s_DeviceKeys, device.Key);
                            if (d < 0)
                                throw device.Value.Error($"unknown device \"{device.Key}\"; expected \"head\", " +
                                                         "\"leftHand\" or \"rightHand\"");
                            header[(TrackerDevice)d] = RecordedDevice.FromJson(device.Value);
                        }
                        break;
                    default:
                        throw value.Error($"unknown header member \"{member.Key}\"; expected one of " +
                                          string.Join(", ", s_Members));
                }
            }
            return header;
        }

        static string Text(JsonValue value, string what) =>
            value.Kind == JsonKind.String ? value.AsString() : throw value.Error($"{what}: expected a string");

        static double Rate(JsonValue value, string what)
        {
            if (value.Kind != JsonKind.Number) throw value.Error($"{what}: expected a number of Hz");
            double rate = value.AsDouble();
            if (!(rate >= 0) || double.IsInfinity(rate))
                throw value.Error($"{what}: expected a rate of 0 Hz (unknown) or more, found {rate}");
            return rate;
        }

        /// <summary>Writes the header block: the version line, then the JSON object, each line after '# '.</summary>
        public void Write(TextWriter writer)
        {
            writer.Write(Magic);
            writer.Write(' ');
            writer.Write(FormatVersion.ToString(CultureInfo.InvariantCulture));
            writer.Write('\n');
            foreach (var line in ToJson().ToJson(true).Split('\n'))
            {
                writer.Write("# ");
                writer.Write(line);
                writer.Write('\n');
            }
        }

        /// <summary>
        /// Parses a header block: its lines (each starting with '#') and their 1-based line numbers in the file.
        /// Errors name <paramref name="source"/>, the line and the column.
        /// </summary>
        internal static TrackerRecordingHeader ParseBlock(IReadOnlyList<KeyValuePair<int, string>> lines,
            string source)
        {
            var first = lines[0];
            var version = first.Value.StartsWith(Magic, StringComparison.Ordinal)
                ? first.Value.Substring(Magic.Length).Trim() : null;
            if (version == null || !int.TryParse(version, NumberStyles.None, CultureInfo.InvariantCulture, out int v))
                throw new TrackerRecordingException(
                    $"a header block starts with '{Magic} {FormatVersion}', found '{first.Value.Trim()}'", source,
                    first.Key, 1);
            if (v != FormatVersion)
                throw new TrackerRecordingException(
                    $"header format {v}: this reader knows format {FormatVersion} (a newer version wrote the file?)",
                    source, first.Key, 1);
            if (lines.Count == 1)
                throw new TrackerRecordingException("expected the header's JSON object on the '#' lines after " +
                                                    "this one, found none", source, first.Key);

            // The JSON text keeps the file's lines and columns ('#' becomes a space), so its errors point into the
            // file.
            var text = new StringBuilder();
            int line = 1;
            for (int i = 1; i < lines.Count; i++)
            {
                while (line < lines[i].Key)
                {
                    text.Append('\n');
                    line++;
                }
                text.Append(' ').Append(lines[i].Value, 1, lines[i].Value.Length - 1);
            }
            try
            {
                return FromJson(JsonValue.Parse(text.ToString(), source));
            }
            catch (JsonFormatException e)
            {
                var prefix = $"{source ?? "JSON"}:{e.Line}:{e.Column}: ";
                var message = e.Message.StartsWith(prefix, StringComparison.Ordinal)
                    ? e.Message.Substring(prefix.Length) : e.Message;
                throw new TrackerRecordingException("header: " + message, source,
                    e.Line > 0 ? e.Line : first.Key, e.Column);
            }
        }
    }
}
