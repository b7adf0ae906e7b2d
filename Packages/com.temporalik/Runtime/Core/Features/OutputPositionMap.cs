using System;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// The linear map from a <c>head-aligned</c> output vector to the positions of the canonical joints in the heading
    /// frame (body-size units), for one skeleton: what a training loss needs to score positions without knowing any
    /// kinematics. The layout stores each joint's global rotation by its first two columns (a = R·x, b = R·y), so a bone
    /// <c>o</c> hanging from it moves its child by <c>o.x·a + o.y·b + o.z·(a × b)</c>; the map keeps the first two terms,
    /// which are linear. The dropped third term is the bones' forward component: on the shipped model's reference skeleton
    /// 0.086 body sizes for the toe and 0.024 for the spine, under 0.005 elsewhere.
    /// Exact (up to rounding) for a skeleton whose offsets have no z component.
    /// </summary>
    public static class OutputPositionMap
    {
        /// <summary>Rows of the map: x, y, z of each canonical joint in order.</summary>
        public const int RowCount = 3 * CanonicalSkeleton.JointCount;

        /// <summary>True when <paramref name="layout"/>'s outputs are positions and global rotations that the map can read.</summary>
        public static bool Supports(IFeatureSet layout) => layout is HeadAlignedFeatureSet;

        /// <summary>
        /// The map, row-major [<see cref="RowCount"/>, <c>layout.OutputSize</c>]: positions = map · output, in units of
        /// <paramref name="bodySize"/> (the skeleton's offsets are divided by it, as the layout divides its lengths).
        /// </summary>
        public static float[] Create(IFeatureSet layout, Skeleton skeleton, float bodySize)
        {
            if (layout == null) throw new ArgumentNullException(nameof(layout));
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            if (!Supports(layout)) throw new ArgumentException($"the '{layout.Name}' layout has no linear position map (it needs global rotations as 6D columns)", nameof(layout));
            if (skeleton.JointCount != CanonicalSkeleton.JointCount) throw new ArgumentException($"expected the canonical skeleton of {CanonicalSkeleton.JointCount} joints, found {skeleton.JointCount}", nameof(skeleton));
            if (!(bodySize > 0) || float.IsInfinity(bodySize)) throw new ArgumentOutOfRangeException(nameof(bodySize), bodySize, "body size must be a positive length in metres");

            int columns = layout.OutputSize;
            var map = new float[RowCount * columns];
            int hips = FieldOffset(layout, "Hips.position");
            for (int axis = 0; axis < 3; axis++) map[axis * columns + hips + axis] = 1;
            for (int j = 1; j < CanonicalSkeleton.JointCount; j++)
            {
                int parent = CanonicalSkeleton.Parents[j];
                if (parent >= j) throw new InvalidOperationException("canonical joints must come after their parents");
                var offset = skeleton.RestOffsets[j] / bodySize;
                int rotation = FieldOffset(layout, CanonicalSkeleton.JointNames[parent] + ".rotation");
                for (int axis = 0; axis < 3; axis++)
                {
                    int row = (3 * j + axis) * columns, parentRow = (3 * parent + axis) * columns;
                    for (int c = 0; c < columns; c++) map[row + c] = map[parentRow + c];
                    map[row + rotation + axis] += offset.X;     // a = R·x
                    map[row + rotation + 3 + axis] += offset.Y; // b = R·y
                }
            }
            return map;
        }

        static int FieldOffset(IFeatureSet layout, string name)
        {
            foreach (var field in layout.Outputs)
                if (field.Name == name) return field.Offset;
            throw new ArgumentException($"the '{layout.Name}' layout has no output '{name}'", nameof(layout));
        }
    }
}
