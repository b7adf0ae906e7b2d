namespace TemporalIK.Core.Bvh
{
    /// <summary>One motion channel of a BVH joint, as named in its CHANNELS line.</summary>
    public enum BvhChannel : byte
    {
        XPosition,
        YPosition,
        ZPosition,
        XRotation,
        YRotation,
        ZRotation,
    }

    public static class BvhChannelExtensions
    {
        public static bool IsPosition(this BvhChannel channel) => channel <= BvhChannel.ZPosition;

        public static bool IsRotation(this BvhChannel channel) => channel >= BvhChannel.XRotation;

        /// <summary>0, 1 or 2 for the X, Y or Z axis of the channel.</summary>
        public static int Axis(this BvhChannel channel) => (int)channel % 3;

        /// <summary>The keyword a BVH file uses for the channel, e.g. <c>Zrotation</c>.</summary>
        public static string ToKeyword(this BvhChannel channel)
        {
            switch (channel)
            {
                case BvhChannel.XPosition: return "Xposition";
                case BvhChannel.YPosition: return "Yposition";
                case BvhChannel.ZPosition: return "Zposition";
                case BvhChannel.XRotation: return "Xrotation";
                case BvhChannel.YRotation: return "Yrotation";
                default: return "Zrotation";
            }
        }
    }
}
