using System.Numerics;

namespace TemporalIK.Core.PostProcessing
{
    /// <summary>What the grounding stage knows about one foot after the last pose.</summary>
    public struct FootContact
    {
        /// <summary>Whether the foot is in contact (locked, or blending into its lock).</summary>
        public bool InContact;

        /// <summary>How much the lock holds the foot, 0 (the network's foot) to 1 (locked); eases in and out.</summary>
        public float Weight;

        /// <summary>The linear ramp behind <see cref="Weight"/> (its smoothstep).</summary>
        public float Ramp;

        /// <summary>Where the ankle is locked (world).</summary>
        public Vector3 Lock;

        /// <summary>The foot's global rotation while locked (its rotation at touch-down).</summary>
        public Quaternion LockRotation;

        /// <summary>The ankle of the previous pose as it came into the stage, for its speed.</summary>
        public Vector3 PreviousAnkle;

        /// <summary>Seconds the current contact has held (model contacts), for the lock's running average.</summary>
        public float HeldSeconds;

        /// <summary>Whether <see cref="PreviousAnkle"/> holds a pose.</summary>
        public bool HasPrevious;

        /// <summary>
        /// With a model's contacts: whether the heel (ankle) is planted by the contact probability's hysteresis.
        /// </summary>
        public bool HeelDown;

        /// <summary>
        /// With a model's contacts: whether the toe is planted by the contact probability's hysteresis.
        /// </summary>
        public bool ToeDown;

        /// <summary>
        /// With a model's contacts: whether the lock holds the toe (<see cref="ToeLock"/>; the heel has lifted and the
        /// foot rolls over its toe) instead of the ankle (<see cref="Lock"/>).
        /// </summary>
        public bool OnToe;

        /// <summary>Where the toe is locked (world) while <see cref="OnToe"/>.</summary>
        public Vector3 ToeLock;

        /// <summary>
        /// With a model's contacts: the lock broke because the leg could not reach it; no new lock until the contact
        /// ends or the release has eased out.
        /// </summary>
        public bool OutOfReach;
    }
}
