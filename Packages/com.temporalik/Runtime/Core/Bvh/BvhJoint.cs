using System.Collections.Generic;
using System.Numerics;

namespace TemporalIK.Core.Bvh
{
    /// <summary>
    /// A ROOT, JOINT or End Site of a BVH hierarchy, in the file's own axes and units.
    /// End Sites are kept (they carry the tip offsets of heads, hands and feet) and have no channels.
    /// </summary>
    public sealed class BvhJoint
    {
        readonly List<BvhJoint> m_Children = new List<BvhJoint>();

        public BvhJoint(string name, BvhJoint parent, Vector3 offset, BvhChannel[] channels, int channelStart, bool isEndSite)
        {
            Name = name;
            Parent = parent;
            Offset = offset;
            Channels = channels;
            ChannelStart = channelStart;
            IsEndSite = isEndSite;
            parent?.m_Children.Add(this);
        }

        /// <summary>Joint name; End Sites are named after their parent plus <c>_End</c> unless the file names them.</summary>
        public string Name { get; }

        public BvhJoint Parent { get; }

        public IReadOnlyList<BvhJoint> Children => m_Children;

        /// <summary>OFFSET from the parent; for a joint with position channels, its rest position.</summary>
        public Vector3 Offset { get; }

        /// <summary>Channels in file order. The order of the rotation channels is the joint's rotation order.</summary>
        public BvhChannel[] Channels { get; }

        /// <summary>Index of this joint's first channel within a motion frame.</summary>
        public int ChannelStart { get; }

        public bool IsEndSite { get; }

        /// <summary>Index in <see cref="BvhDocument.Joints"/> (depth-first, End Sites included).</summary>
        public int Index { get; internal set; }

        public bool HasPositionChannels
        {
            get
            {
                foreach (var c in Channels)
                    if (c.IsPosition()) return true;
                return false;
            }
        }
    }
}
