using TemporalIK.Core.Serialization;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// One named block of a feature vector: columns [<see cref="Offset"/>, Offset + <see cref="Size"/>), what they
    /// hold (<see cref="Kind"/>: position, height, rotation6d, sincos, velocity, yawRate) and in which frame
    /// (<see cref="Space"/>: heading, world, or local = relative to the parent joint).
    /// </summary>
    public readonly struct FeatureField
    {
        public FeatureField(string name, int offset, int size, string kind, string space)
        {
            Name = name;
            Offset = offset;
            Size = size;
            Kind = kind;
            Space = space;
        }

        public string Name { get; }

        public int Offset { get; }

        public int Size { get; }

        public string Kind { get; }

        public string Space { get; }

        /// <summary><c>{ "name", "offset", "size", "kind", "space" }</c>.</summary>
        public JsonValue ToJson() => JsonValue.NewObject()
            .Set("name", Name)
            .Set("offset", Offset)
            .Set("size", Size)
            .Set("kind", Kind)
            .Set("space", Space);

        public override string ToString() => $"{Name} [{Offset}, {Offset + Size}) {Kind} in {Space}";
    }
}
