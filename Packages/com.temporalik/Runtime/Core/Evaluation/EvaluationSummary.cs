namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Accuracy figures of a prediction against ground truth: the report's metrics (per-joint rotation error,
    /// hip position error, device-to-joint distance) plus joint position error and jitter.
    /// </summary>
    public sealed class EvaluationSummary
    {
        public EvaluationSummary(int jointCount)
        {
            JointPositionErrorCm = new double[jointCount];
            JointGeodesicErrorDeg = new double[jointCount];
            JointEulerErrorDeg = new double[jointCount];
        }

        public long FrameCount { get; set; }

        /// <summary>Mean global position error per joint, cm.</summary>
        public double[] JointPositionErrorCm { get; }

        /// <summary>Mean geodesic angle between predicted and true local rotations per joint, degrees.</summary>
        public double[] JointGeodesicErrorDeg { get; }

        /// <summary>Mean absolute difference of the three Euler channels of the local rotation (the report's Table 4.2), degrees.</summary>
        public double[] JointEulerErrorDeg { get; }

        public double MeanJointPositionErrorCm { get; set; }

        /// <summary>Mean position error of the eight leg joints (UpLeg, Leg, Foot, ToeBase, both sides), cm.</summary>
        public double LowerBodyPositionErrorCm { get; set; }

        /// <summary>Hips (root) position error, cm.</summary>
        public double HipPositionErrorCm { get; set; }

        /// <summary>Distance from the predicted Head, LeftHand, RightHand joints to where the devices put them, cm (the report's Table 4.3).</summary>
        public double[] DeviceDistanceCm { get; } = new double[3];

        public double MeanEulerErrorDeg { get; set; }

        public double MeanGeodesicErrorDeg { get; set; }

        /// <summary>Mean jerk magnitude of the predicted joint positions, m/s³.</summary>
        public double JitterPredicted { get; set; }

        /// <summary>Mean jerk magnitude of the true joint positions, m/s³.</summary>
        public double JitterTruth { get; set; }

        public double JitterRatio => JitterTruth > 0 ? JitterPredicted / JitterTruth : 0;

        public double MeanDeviceDistanceCm => (DeviceDistanceCm[0] + DeviceDistanceCm[1] + DeviceDistanceCm[2]) / 3;
    }
}
