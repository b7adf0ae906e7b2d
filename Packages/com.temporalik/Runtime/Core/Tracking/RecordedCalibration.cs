using System;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// The calibration in force when a recording was made (taken before it, usually from a T-pose): the wearer's body
    /// size, arm span and (when stated) hip height, and the device offsets, as a recording's header carries them. As
    /// JSON: <c>{ "bodySize": 1.62, "armSpan": 1.55, "hipHeight": 0.95, "capturedAt": "2026-05-01T10:00:00Z",
    /// "deviceOffsets": { ... } }</c> with the offsets in the <see cref="DeviceOffsets"/> form (each device's placement
    /// on its joint); <c>armSpan</c> and <c>hipHeight</c> 0 or absent are unknown.
    /// </summary>
    public sealed class RecordedCalibration
    {
        /// <summary>
        /// A calibration of the given body size, arm span (0: unknown), offsets (null: identity) and hip height (0:
        /// unknown).
        /// </summary>
        public RecordedCalibration(float bodySize, float armSpan, DeviceOffsets offsets = null, string capturedAt = "",
            float hipHeight = 0)
        {
            if (!(bodySize > 0.5f && bodySize < 3f))
                throw new ArgumentOutOfRangeException(nameof(bodySize), bodySize,
                    "the body size (standing head height) must be between 0.5 and 3 metres");
            if (!(armSpan >= 0f && armSpan < 4f))
                throw new ArgumentOutOfRangeException(nameof(armSpan), armSpan,
                    "the arm span must be between 0 and 4 metres (0: unknown)");
            if (!(hipHeight >= 0f && hipHeight < 3f))
                throw new ArgumentOutOfRangeException(nameof(hipHeight), hipHeight,
                    "the hip height must be between 0 and 3 metres (0: unknown)");
            BodySize = bodySize;
            ArmSpan = armSpan;
            HipHeight = hipHeight;
            Offsets = offsets ?? DeviceOffsets.Identity;
            CapturedAt = capturedAt ?? "";
        }

        /// <summary>Standing head height, metres (the body size the model normalises by).</summary>
        public float BodySize { get; }

        /// <summary>Wrist-to-wrist distance in the T-pose, metres (0: unknown).</summary>
        public float ArmSpan { get; }

        /// <summary>Height of the hips joint above the floor standing, metres (0: unknown).</summary>
        public float HipHeight { get; }

        /// <summary>Each device's placement on its joint.</summary>
        public DeviceOffsets Offsets { get; }

        /// <summary>When the calibration was captured (UTC, ISO 8601), or empty.</summary>
        public string CapturedAt { get; }

        /// <summary>The JSON form described on the type.</summary>
        public JsonValue ToJson()
        {
            var json = JsonValue.NewObject().Set("bodySize", BodySize).Set("armSpan", ArmSpan);
            if (HipHeight > 0) json.Set("hipHeight", HipHeight);
            if (CapturedAt.Length > 0) json.Set("capturedAt", CapturedAt);
            return json.Set("deviceOffsets", Offsets.ToJson());
        }

        /// <summary>Reads the JSON form; errors name the file, line and column of the bad value.</summary>
        public static RecordedCalibration FromJson(JsonValue json)
        {
            if (json.Kind != JsonKind.Object)
                throw json.Error("expected an object with \"bodySize\", \"armSpan\" and \"deviceOffsets\"");
            float bodySize = 0, armSpan = 0, hipHeight = 0;
            string capturedAt = "";
            DeviceOffsets offsets = null;
            bool hasBodySize = false;
            foreach (var member in json.Members)
            {
                var value = member.Value;
                switch (member.Key)
                {
                    case "bodySize":
                        bodySize = Number(value, "bodySize");
                        if (!(bodySize > 0.5f && bodySize < 3f))
                            throw value.Error($"bodySize: expected a standing head height between 0.5 and 3 m, " +
                                              $"found {bodySize}");
                        hasBodySize = true;
                        break;
                    case "armSpan":
                        armSpan = Number(value, "armSpan");
                        if (!(armSpan >= 0f && armSpan < 4f))
                            throw value.Error($"armSpan: expected 0 to 4 m (0: unknown), found {armSpan}");
                        break;
                    case "hipHeight":
                        hipHeight = Number(value, "hipHeight");
                        if (!(hipHeight >= 0f && hipHeight < 3f))
                            throw value.Error($"hipHeight: expected 0 (unknown) to 3 m, found {hipHeight}");
                        break;
                    case "capturedAt":
                        capturedAt = value.Kind == JsonKind.String ? value.AsString()
                            : throw value.Error("capturedAt: expected a string (UTC, ISO 8601)");
                        break;
                    case "deviceOffsets":
                        offsets = DeviceOffsets.FromJson(value);
                        break;
                    default:
                        throw value.Error($"unknown member \"{member.Key}\"; expected \"bodySize\", \"armSpan\", " +
                                          "\"hipHeight\", \"capturedAt\" or \"deviceOffsets\"");
                }
            }
            if (!hasBodySize) throw json.Error("the calibration lacks \"bodySize\" (standing head height, metres)");
            return new RecordedCalibration(bodySize, armSpan, offsets, capturedAt, hipHeight);
        }

        static float Number(JsonValue value, string what) =>
            value.Kind == JsonKind.Number ? value.AsFloat() : throw value.Error($"{what}: expected a number of metres");
    }
}
