using System.Numerics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>What the grounding stage knows about one foot after the last pose.</summary>
    public struct FootContact
    {
        /// <summary>Whether the foot is locked to the floor.</summary>
        public bool InContact;

        /// <summary>Where the ankle is locked (world), while <see cref="InContact"/>.</summary>
        public Vector3 Lock;

        /// <summary>Seconds of the release blend still to go (0 when not releasing).</summary>
        public float ReleaseRemaining;

        /// <summary>Ankle offset from the network's at the release, faded out over the release.</summary>
        public Vector3 ReleaseOffset;

        /// <summary>The ankle of the previous pose as it came into the stage, for its speed.</summary>
        public Vector3 PreviousAnkle;

        /// <summary>Whether <see cref="PreviousAnkle"/> holds a pose.</summary>
        public bool HasPrevious;
    }
}
