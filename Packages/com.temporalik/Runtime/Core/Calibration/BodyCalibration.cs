using System;
using TemporalIK.Core.Features;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// What a calibration learns about one user: the offsets from each device to its joint, and the body size the
    /// model normalises by. Applying it turns raw device poses into the joint poses the model was trained on.
    /// </summary>
    public sealed class BodyCalibration
    {
        /// <summary>
        /// A calibration from the three devices' offsets on their joints, the body size, the arm span (0: not
        /// measured) and the hip height (0: not known, the usual case: a T-pose does not show it).
        /// </summary>
        public BodyCalibration(DeviceOffset head, DeviceOffset leftHand, DeviceOffset rightHand, float bodySize,
            float armSpan, float hipHeight = 0f)
        {
            if (!Features.BodySize.IsPlausible(bodySize))
                throw new ArgumentOutOfRangeException(nameof(bodySize), bodySize,
                    "the body size (standing head height) must be between 0.5 and 3 metres");
            if (!(armSpan >= 0f && armSpan < 4f))
                throw new ArgumentOutOfRangeException(nameof(armSpan), armSpan,
                    "arm span must be between 0 and 4 metres");
            if (armSpan > 0 && !(armSpan / bodySize >= BodyProportions.MinArmSpan
                && armSpan / bodySize <= BodyProportions.MaxArmSpan))
                throw new ArgumentOutOfRangeException(nameof(armSpan), armSpan,
                    $"an arm span of {armSpan:0.00} m is {armSpan / bodySize:0.00} head heights of {bodySize:0.00} " +
                    $"m; expected {BodyProportions.MinArmSpan} to {BodyProportions.MaxArmSpan} (arms straight out " +
                    "in the T-pose?)");
            if (!(hipHeight == 0 || (hipHeight / bodySize >= BodyProportions.MinHipHeight
                && hipHeight / bodySize <= BodyProportions.MaxHipHeight)))
                throw new ArgumentOutOfRangeException(nameof(hipHeight), hipHeight,
                    $"a hip height of {hipHeight:0.00} m is {hipHeight / bodySize:0.00} head heights of " +
                    $"{bodySize:0.00} m; expected 0 (unknown) or {BodyProportions.MinHipHeight} to " +
                    $"{BodyProportions.MaxHipHeight}");
            Head = head;
            LeftHand = leftHand;
            RightHand = rightHand;
            BodySize = bodySize;
            ArmSpan = armSpan;
            HipHeight = hipHeight;
        }

        /// <summary>Where the headset sits on the Head joint.</summary>
        public DeviceOffset Head { get; }

        /// <summary>Where the left controller sits on the LeftHand (wrist) joint.</summary>
        public DeviceOffset LeftHand { get; }

        /// <summary>Where the right controller sits on the RightHand (wrist) joint.</summary>
        public DeviceOffset RightHand { get; }

        /// <summary>
        /// Standing head height in metres: the Head joint's height above the floor, the body size of
        /// Documentation~/model-format.md.
        /// </summary>
        public float BodySize { get; }

        /// <summary>Distance between the two wrist joints in the T-pose, metres.</summary>
        public float ArmSpan { get; }

        /// <summary>
        /// Height of the hips joint above the floor standing, metres, or 0 where it is not known (a T-pose of the
        /// three devices does not show it; a user may state it).
        /// </summary>
        public float HipHeight { get; }

        /// <summary>
        /// The body's proportions as a model takes them: the measured arm span and the stated hip height over the
        /// body size, each 0 (unknown) where not measured.
        /// </summary>
        public BodyProportions Proportions => new BodyProportions(
            ArmSpan > 0 ? ArmSpan / BodySize : 0, HipHeight > 0 ? HipHeight / BodySize : 0);

        /// <summary>Arm span over head height; a model skeleton's own ratio tells how far this user differs.</summary>
        public float ArmSpanRatio => ArmSpan / BodySize;

        /// <summary>No offsets (devices are joints) for a body of the given head height.</summary>
        public static BodyCalibration Uncalibrated(float bodySize) =>
            new BodyCalibration(DeviceOffset.Identity, DeviceOffset.Identity, DeviceOffset.Identity, bodySize, 0f);

        /// <summary>The offset for one device.</summary>
        public DeviceOffset Offset(TrackerDevice device) =>
            device == TrackerDevice.Head ? Head : device == TrackerDevice.LeftHand ? LeftHand : RightHand;

        /// <summary>
        /// Joint poses for a frame of device poses; time and tracked flags are kept. Allocates nothing.
        /// </summary>
        public void Apply(in TrackerFrame devices, out TrackerFrame joints)
        {
            joints.Time = devices.Time;
            joints.Head = Head.Remove(devices.Head);
            joints.LeftHand = LeftHand.Remove(devices.LeftHand);
            joints.RightHand = RightHand.Remove(devices.RightHand);
        }
    }
}
