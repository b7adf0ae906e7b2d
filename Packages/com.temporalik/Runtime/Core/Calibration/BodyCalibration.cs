using System;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Core.Calibration
{
    /// <summary>
    /// What a calibration learns about one user: the offsets from each device to its joint, and the body size the
    /// model normalises by. Applying it turns raw device poses into the joint poses the model was trained on.
    /// </summary>
    public sealed class BodyCalibration
    {
        public BodyCalibration(JointOffset head, JointOffset leftHand, JointOffset rightHand, float height, float armSpan)
        {
            if (!Features.BodySize.IsPlausible(height))
                throw new ArgumentOutOfRangeException(nameof(height), height, "standing head height must be between 0.5 and 3 metres");
            if (!(armSpan >= 0f && armSpan < 4f))
                throw new ArgumentOutOfRangeException(nameof(armSpan), armSpan, "arm span must be between 0 and 4 metres");
            Head = head;
            LeftHand = leftHand;
            RightHand = rightHand;
            Height = height;
            ArmSpan = armSpan;
        }

        /// <summary>Offset from the headset to the Head joint.</summary>
        public JointOffset Head { get; }

        /// <summary>Offset from the left controller to the LeftHand (wrist) joint.</summary>
        public JointOffset LeftHand { get; }

        /// <summary>Offset from the right controller to the RightHand (wrist) joint.</summary>
        public JointOffset RightHand { get; }

        /// <summary>
        /// Standing head height in metres: the Head joint's height above the floor, the body size of
        /// Documentation~/model-format.md.
        /// </summary>
        public float Height { get; }

        /// <summary>Distance between the two wrist joints in the T-pose, metres.</summary>
        public float ArmSpan { get; }

        /// <summary>Arm span over head height; a model skeleton's own ratio tells how far this user differs.</summary>
        public float ArmSpanRatio => ArmSpan / Height;

        /// <summary>No offsets (devices are joints) for a body of the given head height.</summary>
        public static BodyCalibration Uncalibrated(float height) =>
            new BodyCalibration(JointOffset.Identity, JointOffset.Identity, JointOffset.Identity, height, 0f);

        /// <summary>The offset for one device.</summary>
        public JointOffset Offset(TrackerDevice device) =>
            device == TrackerDevice.Head ? Head : device == TrackerDevice.LeftHand ? LeftHand : RightHand;

        /// <summary>Joint poses for a frame of device poses; time and tracked flags are kept. Allocates nothing.</summary>
        public void Apply(in TrackerFrame devices, out TrackerFrame joints)
        {
            joints.Time = devices.Time;
            joints.Head = Head.Apply(devices.Head);
            joints.LeftHand = LeftHand.Apply(devices.LeftHand);
            joints.RightHand = RightHand.Apply(devices.RightHand);
        }
    }
}
