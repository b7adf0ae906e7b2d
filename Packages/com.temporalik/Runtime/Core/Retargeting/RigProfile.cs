using System;
using System.Collections.Generic;
using System.Text;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.Retargeting
{
    /// <summary>
    /// What a mocap rig needs to become canonical motion: which source joint stands for each canonical joint,
    /// the file's units and handedness, and whether its first frame is synthetic. The three rigs of
    /// the shared data are built in and recognised from joint names (<see cref="Detect"/>).
    /// </summary>
    public sealed class RigProfile
    {
        /// <param name="name">Short name for messages and data set records, e.g. "cmu".</param>
        /// <param name="sourceJoints">The source joint for each canonical joint, in <see cref="CanonicalSkeleton"/> order. An End
        /// Site is named as the reader names it (parent name plus <c>_End</c>).</param>
        /// <param name="signature">Joint names whose presence (with every source joint) identifies the rig.</param>
        /// <param name="unitScale">Metres per file unit.</param>
        /// <param name="mirrorX">The files are right-handed: mirror X into runtime space.</param>
        /// <param name="dropFirstFrame">The files' frame 0 is synthetic (a converter's T-pose or rest pose), not motion.</param>
        public RigProfile(string name, string description, IReadOnlyList<string> sourceJoints, IReadOnlyList<string> signature,
            float unitScale, bool mirrorX, bool dropFirstFrame)
        {
            if (string.IsNullOrEmpty(name)) throw new ArgumentException("a rig needs a name", nameof(name));
            if (sourceJoints == null || sourceJoints.Count != CanonicalSkeleton.JointCount)
                throw new ArgumentException($"rig '{name}' must name a source joint for each of the {CanonicalSkeleton.JointCount} canonical joints", nameof(sourceJoints));
            for (int i = 0; i < sourceJoints.Count; i++)
                if (string.IsNullOrEmpty(sourceJoints[i]))
                    throw new ArgumentException($"rig '{name}' names no source joint for {CanonicalSkeleton.JointNames[i]}", nameof(sourceJoints));
            if (!(unitScale > 0) || float.IsInfinity(unitScale))
                throw new ArgumentOutOfRangeException(nameof(unitScale), unitScale, "metres per file unit must be positive and finite");
            Name = name;
            Description = description ?? name;
            SourceJoints = sourceJoints;
            Signature = signature ?? Array.Empty<string>();
            UnitScale = unitScale;
            MirrorX = mirrorX;
            DropFirstFrame = dropFirstFrame;
        }

        public string Name { get; }

        public string Description { get; }

        /// <summary>The source joint name for each canonical joint (index = canonical joint index).</summary>
        public IReadOnlyList<string> SourceJoints { get; }

        /// <summary>Joint names that tell this rig from the others.</summary>
        public IReadOnlyList<string> Signature { get; }

        /// <summary>Metres per file unit.</summary>
        public float UnitScale { get; }

        public bool MirrorX { get; }

        public bool DropFirstFrame { get; }

        /// <summary>Import settings for this rig's files: its handedness, units and first-frame rule.</summary>
        public BvhImportSettings CreateImportSettings() => new BvhImportSettings
        {
            MirrorX = MirrorX,
            UnitScale = UnitScale,
            DropFirstFrame = DropFirstFrame,
        };

        /// <summary>True when the document has every signature joint and every mapped source joint.</summary>
        public bool Matches(BvhDocument document)
        {
            var names = NamesOf(document);
            return Matches(names.Contains);
        }

        bool Matches(Func<string, bool> has)
        {
            foreach (var s in Signature)
                if (!has(s)) return false;
            foreach (var s in SourceJoints)
                if (!has(s)) return false;
            return true;
        }

        /// <summary>CMU in the cgspeed "MotionBuilder-friendly" conversion: 31 joints named like the canonical ones plus
        /// LowerBack, Neck1, hip joints, fingers and thumbs; 1 unit = 0.05644 m; frame 0 is the converter's T-pose.</summary>
        public static RigProfile CmuMotionBuilder { get; } = new RigProfile(
            "cmu", "CMU, cgspeed MotionBuilder-friendly",
            CanonicalSkeleton.JointNames,
            new[] { "Hips", "LHipJoint", "RHipJoint", "LowerBack", "Neck1" },
            0.05644f, mirrorX: true, dropFirstFrame: true);

        /// <summary>CMU in the cgspeed "Daz-friendly" conversion: root <c>hip</c>, abdomen/chest/neck/head, collars, buttocks
        /// (folded), no toes (the toe joints are the foot End Sites); centimetre-like units; frame 0 is a rest pose to drop.</summary>
        public static RigProfile CmuDaz { get; } = new RigProfile(
            "daz", "CMU, cgspeed Daz-friendly",
            new[]
            {
                "hip", "abdomen", "chest", "neck", "head",
                "lCollar", "lShldr", "lForeArm", "lHand",
                "rCollar", "rShldr", "rForeArm", "rHand",
                "lThigh", "lShin", "lFoot", "lFoot_End",
                "rThigh", "rShin", "rFoot", "rFoot_End",
            },
            new[] { "hip", "abdomen", "chest", "lButtock", "rButtock" },
            0.01f, mirrorX: true, dropFirstFrame: true);

        /// <summary>ACCAD (Vicon, skeletons attached in MotionBuilder): the canonical names plus ToSpine (folded) in most
        /// files; centimetres; the root OFFSET is a world position; no synthetic frame.</summary>
        public static RigProfile Accad { get; } = new RigProfile(
            "accad", "ACCAD, MotionBuilder naming",
            CanonicalSkeleton.JointNames,
            new[] { "Hips" },
            0.01f, mirrorX: true, dropFirstFrame: false);

        /// <summary>The built-in rigs, in the order <see cref="Detect"/> tries them (most specific first).</summary>
        public static IReadOnlyList<RigProfile> KnownRigs { get; } = new[] { CmuMotionBuilder, CmuDaz, Accad };

        /// <summary>The first known rig the document's joint names match, or false.</summary>
        public static bool TryDetect(BvhDocument document, out RigProfile rig)
        {
            var names = NamesOf(document);
            foreach (var candidate in KnownRigs)
            {
                if (candidate.Matches(names.Contains))
                {
                    rig = candidate;
                    return true;
                }
            }
            rig = null;
            return false;
        }

        /// <summary>The known rig the document's joint names match; throws naming the file and what each rig lacks.</summary>
        public static RigProfile Detect(BvhDocument document)
        {
            if (TryDetect(document, out var rig)) return rig;
            var names = NamesOf(document);
            var message = new StringBuilder();
            message.Append(document.SourceName).Append(": the joint names match no known rig (root '")
                .Append(document.Joints.Count > 0 ? document.Root.Name : "none").Append("', ")
                .Append(document.Joints.Count).Append(" joints with End Sites)");
            foreach (var candidate in KnownRigs)
            {
                var missing = new List<string>();
                foreach (var s in candidate.Signature)
                    if (!names.Contains(s) && !missing.Contains(s)) missing.Add(s);
                foreach (var s in candidate.SourceJoints)
                    if (!names.Contains(s) && !missing.Contains(s)) missing.Add(s);
                message.Append("; ").Append(candidate.Name).Append(" lacks ").Append(string.Join(", ", missing));
            }
            throw new ArgumentException(message.ToString());
        }

        static HashSet<string> NamesOf(BvhDocument document)
        {
            var names = new HashSet<string>(StringComparer.Ordinal);
            foreach (var j in document.Joints) names.Add(j.Name);
            return names;
        }

        public override string ToString() => Name;
    }
}
