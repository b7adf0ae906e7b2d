namespace TemporalIK.Core.Serialization
{
    /// <summary>The kind of a <see cref="JsonValue"/>.</summary>
    public enum JsonKind : byte
    {
        Null,
        Bool,
        Number,
        String,
        Array,
        Object,
    }
}
