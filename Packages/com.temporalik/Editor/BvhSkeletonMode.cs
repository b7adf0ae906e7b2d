namespace TemporalIK.Editor
{
    /// <summary>Which skeleton a .bvh file imports as.</summary>
    public enum BvhSkeletonMode
    {
        /// <summary>
        /// The 21-joint canonical skeleton when the file's rig is one the package knows (CMU MotionBuilder and Daz
        /// conversions, ACCAD), so humanoid avatars can play it; the file's own skeleton otherwise.
        /// </summary>
        CanonicalWhenRigKnown,

        /// <summary>The file's own hierarchy, End Sites included.</summary>
        FileSkeleton,
    }
}
