using System;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// The network's belief, for one tick, that each foot joint is planted on the floor: a probability per heel
    /// (the ankle, <c>LeftFoot</c>/<c>RightFoot</c>) and per toe (<c>LeftToeBase</c>/<c>RightToeBase</c>). Models
    /// without contact outputs leave <see cref="Known"/> false, and consumers fall back to judging contact from the
    /// pose.
    /// </summary>
    public struct FootContacts
    {
        /// <summary>Joints with a contact output, in output order.</summary>
        public const int Count = 4;

        /// <summary>Probability that the left ankle is planted, 0 to 1.</summary>
        public float LeftHeel;

        /// <summary>Probability that the left toe is planted, 0 to 1.</summary>
        public float LeftToe;

        /// <summary>Probability that the right ankle is planted, 0 to 1.</summary>
        public float RightHeel;

        /// <summary>Probability that the right toe is planted, 0 to 1.</summary>
        public float RightToe;

        /// <summary>Whether the probabilities come from a model (false: none known, all zero).</summary>
        public bool Known;

        /// <summary>Probability that the foot of one side (0 left, 1 right) is planted: its heel's or toe's, the
        /// larger.</summary>
        public float Foot(int side) => side == 0 ? Math.Max(LeftHeel, LeftToe) : Math.Max(RightHeel, RightToe);

        /// <summary>The probability of joint <paramref name="index"/> in output order (left heel, left toe, right
        /// heel, right toe).</summary>
        public float this[int index]
        {
            get => index switch
            {
                0 => LeftHeel,
                1 => LeftToe,
                2 => RightHeel,
                3 => RightToe,
                _ => throw new ArgumentOutOfRangeException(nameof(index), index, "a foot contact index is 0 to 3"),
            };
            set
            {
                switch (index)
                {
                    case 0: LeftHeel = value; break;
                    case 1: LeftToe = value; break;
                    case 2: RightHeel = value; break;
                    case 3: RightToe = value; break;
                    default:
                        throw new ArgumentOutOfRangeException(nameof(index), index, "a foot contact index is 0 to 3");
                }
            }
        }
    }
}
