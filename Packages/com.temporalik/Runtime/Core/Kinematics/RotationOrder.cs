namespace TemporalIK.Core.Kinematics
{
    /// <summary>
    /// The order in which a joint's rotation channels are listed, e.g. <see cref="ZYX"/> for
    /// <c>Zrotation Yrotation Xrotation</c>. The local rotation is the product in listed order,
    /// R = Rz * Ry * Rx for ZYX (column vectors: the last listed axis is applied first).
    /// </summary>
    public enum RotationOrder : byte
    {
        XYZ,
        XZY,
        YXZ,
        YZX,
        ZXY,
        ZYX,
    }
}
