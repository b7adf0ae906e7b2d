using System;
using System.Collections.Generic;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// A feature configuration: how a tick's tracker sample becomes the network's input vector, how a
    /// canonical pose becomes its training target, and how an output vector becomes a pose again.
    /// An instance is one stream of ticks (one wearer): it remembers the previous tick for velocities, and
    /// <see cref="EncodeTarget"/> and <see cref="DecodeOutput"/> use the frame of reference of the last
    /// <see cref="EncodeInput"/> call, so call them for the same tick after it. No method allocates.
    /// Layouts are described in Documentation~/model-format.md; <see cref="FeatureSetFactory"/> rebuilds
    /// an instance from <see cref="Describe"/>'s output.
    /// </summary>
    public interface IFeatureSet
    {
        /// <summary>The configuration's name in model metadata ("head-aligned", "paper").</summary>
        string Name { get; }

        /// <summary>Length of an input vector.</summary>
        int InputSize { get; }

        /// <summary>Length of an output (target) vector.</summary>
        int OutputSize { get; }

        /// <summary>The blocks of the input vector, in order.</summary>
        IReadOnlyList<FeatureField> Inputs { get; }

        /// <summary>The blocks of the output vector, in order.</summary>
        IReadOnlyList<FeatureField> Outputs { get; }

        /// <summary>
        /// The wearer's size in metres (standing head height, see <see cref="Features.BodySize"/>): lengths are
        /// divided by it on the way in and multiplied on the way out, where the configuration normalises.
        /// </summary>
        float BodySize { get; set; }

        /// <summary>
        /// The wearer's proportions (arm span and hip height in head heights). Configurations with proportion inputs
        /// feed them to the network every tick; the others keep them and ignore them.
        /// </summary>
        BodyProportions Proportions { get; set; }

        /// <summary>Whether the outputs end with foot contact logits (<see cref="DecodeContacts"/>).</summary>
        bool HasContacts { get; }

        /// <summary>Forgets the previous tick (start of a new sequence or after a pause).</summary>
        void Reset();

        /// <summary>
        /// Encodes one tick into <paramref name="input"/> (length <see cref="InputSize"/>). A device that is not
        /// tracked, or has non-finite values, is held at its last good pose (the result never holds NaN).
        /// </summary>
        void EncodeInput(in TrackerFrame frame, Span<float> input);

        /// <summary>Encodes the ground-truth pose of the same tick (its global transforms must be current).</summary>
        void EncodeTarget(CanonicalPose pose, Span<float> target);

        /// <summary>
        /// Decodes an output vector of the same tick into <paramref name="pose"/> (locals, root, then FK).
        /// </summary>
        void DecodeOutput(ReadOnlySpan<float> output, CanonicalPose pose);

        /// <summary>
        /// The foot contact probabilities of an output vector; <see cref="FootContacts.Known"/> is false (and every
        /// probability 0) for a configuration without contact outputs.
        /// </summary>
        void DecodeContacts(ReadOnlySpan<float> output, out FootContacts contacts);

        /// <summary>The layout object of model-format.md: name, version, sizes, fields, world x/z columns.</summary>
        JsonValue Describe();
    }
}
