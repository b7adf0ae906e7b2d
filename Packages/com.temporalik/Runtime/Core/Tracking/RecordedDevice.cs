using TemporalIK.Core.Serialization;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// What a recording's header says about one device: its name as the tracking system reported it, and how its
    /// tracked flags were obtained (both free text, empty when unknown).
    /// </summary>
    public sealed class RecordedDevice
    {
        /// <summary>The device's name, e.g. the XR plug-in's <c>InputDevice.name</c> or a HID product string.</summary>
        public string Name { get; set; } = "";

        /// <summary>
        /// How the device's tracked flag (the <c>*_tracked</c> column) was decided, e.g. "isTracked and
        /// trackingState position+rotation" or "HID layout flag".
        /// </summary>
        public string Tracking { get; set; } = "";

        /// <summary>Whether neither the name nor the tracking is known.</summary>
        public bool IsEmpty => string.IsNullOrEmpty(Name) && string.IsNullOrEmpty(Tracking);

        /// <summary><c>{ "name": ..., "tracking": ... }</c>, the members that are known.</summary>
        public JsonValue ToJson()
        {
            var json = JsonValue.NewObject();
            if (!string.IsNullOrEmpty(Name)) json.Set("name", Name);
            if (!string.IsNullOrEmpty(Tracking)) json.Set("tracking", Tracking);
            return json;
        }

        /// <summary>Reads the JSON form; errors name the file, line and column of the bad value.</summary>
        public static RecordedDevice FromJson(JsonValue json)
        {
            if (json.Kind != JsonKind.Object) throw json.Error("expected an object with \"name\" and/or \"tracking\"");
            var device = new RecordedDevice();
            foreach (var member in json.Members)
            {
                if (member.Key == "name") device.Name = Text(member.Value, "name");
                else if (member.Key == "tracking") device.Tracking = Text(member.Value, "tracking");
                else throw member.Value.Error($"unknown member \"{member.Key}\"; expected \"name\" or \"tracking\"");
            }
            return device;
        }

        static string Text(JsonValue value, string what) =>
            value.Kind == JsonKind.String ? value.AsString() : throw value.Error($"{what}: expected a string");
    }
}
