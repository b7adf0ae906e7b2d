using System;
using System.Numerics;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Accumulates the evaluation metrics of predicted canonical poses against ground truth, frame by frame,
    /// over any number of motions. Feed each motion's frames in order and call <see cref="EndMotion"/> between
    /// motions (jitter differences never straddle two motions). Positions are global in metres, rotations local.
    /// </summary>
    public sealed class PoseErrorAccumulator
    {
        /// <summary>Euler order used for the report's Table 4.2 style error: Unity's (Z, then X, then Y applied), i.e. R = Ry Rx Rz.</summary>
        public const RotationOrder ReportEulerOrder = RotationOrder.YXZ;

        static readonly int[] s_LowerBody =
        {
            CanonicalSkeleton.LeftUpLeg, CanonicalSkeleton.LeftLeg, CanonicalSkeleton.LeftFoot, CanonicalSkeleton.LeftToeBase,
            CanonicalSkeleton.RightUpLeg, CanonicalSkeleton.RightLeg, CanonicalSkeleton.RightFoot, CanonicalSkeleton.RightToeBase,
        };

        static readonly int[] s_TrackedJoints = { CanonicalSkeleton.Head, CanonicalSkeleton.LeftHand, CanonicalSkeleton.RightHand };

        readonly int m_JointCount;
        readonly double m_FrameRate;
        readonly double[] m_EulerSum, m_GeodesicSum, m_PositionSum;
        readonly double[] m_DeviceSum = new double[3];
        double m_HipSum;
        long m_Frames;

        // The last three frames of each motion for the third difference (jerk).
        readonly Vector3[][] m_PredictedHistory = new Vector3[3][];
        readonly Vector3[][] m_TruthHistory = new Vector3[3][];
        int m_HistoryCount;
        double m_PredictedJerkSum, m_TruthJerkSum;
        long m_JerkSamples;

        public PoseErrorAccumulator(double frameRate, int jointCount = CanonicalSkeleton.JointCount)
        {
            if (!(frameRate > 0)) throw new ArgumentOutOfRangeException(nameof(frameRate));
            m_FrameRate = frameRate;
            m_JointCount = jointCount;
            m_EulerSum = new double[jointCount];
            m_GeodesicSum = new double[jointCount];
            m_PositionSum = new double[jointCount];
            for (int i = 0; i < 3; i++)
            {
                m_PredictedHistory[i] = new Vector3[jointCount];
                m_TruthHistory[i] = new Vector3[jointCount];
            }
        }

        public long FrameCount => m_Frames;

        /// <summary>Adds one frame. Spans hold one entry per canonical joint.</summary>
        public void Add(
            ReadOnlySpan<Vector3> predictedPositions, ReadOnlySpan<Quaternion> predictedLocalRotations,
            ReadOnlySpan<Vector3> truthPositions, ReadOnlySpan<Quaternion> truthLocalRotations)
        {
            if (predictedPositions.Length < m_JointCount || truthPositions.Length < m_JointCount ||
                predictedLocalRotations.Length < m_JointCount || truthLocalRotations.Length < m_JointCount)
                throw new ArgumentException($"every span needs {m_JointCount} joints");

            for (int j = 0; j < m_JointCount; j++)
            {
                m_PositionSum[j] += Vector3.Distance(predictedPositions[j], truthPositions[j]);
                m_GeodesicSum[j] += RotationError.GeodesicDegrees(predictedLocalRotations[j], truthLocalRotations[j]);
                m_EulerSum[j] += RotationError.MeanAbsoluteEulerDegrees(predictedLocalRotations[j], truthLocalRotations[j], ReportEulerOrder);
            }
            m_HipSum += Vector3.Distance(predictedPositions[CanonicalSkeleton.Hips], truthPositions[CanonicalSkeleton.Hips]);
            for (int d = 0; d < 3; d++)
                m_DeviceSum[d] += Vector3.Distance(predictedPositions[s_TrackedJoints[d]], truthPositions[s_TrackedJoints[d]]);
            m_Frames++;
            AddJerk(predictedPositions, truthPositions);
        }

        /// <summary>Ends the current motion: the next frame starts a new jerk history.</summary>
        public void EndMotion() => m_HistoryCount = 0;

        void AddJerk(ReadOnlySpan<Vector3> predicted, ReadOnlySpan<Vector3> truth)
        {
            if (m_HistoryCount == 3)
            {
                double scale = m_FrameRate * m_FrameRate * m_FrameRate;
                for (int j = 0; j < m_JointCount; j++)
                {
                    m_PredictedJerkSum += Jerk(predicted[j], m_PredictedHistory, j) * scale;
                    m_TruthJerkSum += Jerk(truth[j], m_TruthHistory, j) * scale;
                }
                m_JerkSamples += m_JointCount;
            }
            // Shift the history by one frame (slot 2 is the newest).
            var oldestP = m_PredictedHistory[0];
            var oldestT = m_TruthHistory[0];
            m_PredictedHistory[0] = m_PredictedHistory[1]; m_PredictedHistory[1] = m_PredictedHistory[2]; m_PredictedHistory[2] = oldestP;
            m_TruthHistory[0] = m_TruthHistory[1]; m_TruthHistory[1] = m_TruthHistory[2]; m_TruthHistory[2] = oldestT;
            predicted.Slice(0, m_JointCount).CopyTo(oldestP);
            truth.Slice(0, m_JointCount).CopyTo(oldestT);
            if (m_HistoryCount < 3) m_HistoryCount++;
        }

        static double Jerk(Vector3 current, Vector3[][] history, int j)
        {
            // Third backward difference: p[t] - 3 p[t-1] + 3 p[t-2] - p[t-3].
            var d = current - 3f * history[2][j] + 3f * history[1][j] - history[0][j];
            return d.Length();
        }

        /// <summary>The figures so far (centimetres, degrees, m/s³).</summary>
        public EvaluationSummary Summarize()
        {
            double n = Math.Max(1, m_Frames);
            var s = new EvaluationSummary(m_JointCount) { FrameCount = m_Frames };
            double all = 0, lower = 0;
            for (int j = 0; j < m_JointCount; j++)
            {
                s.JointPositionErrorCm[j] = 100 * m_PositionSum[j] / n;
                s.JointGeodesicErrorDeg[j] = m_GeodesicSum[j] / n;
                s.JointEulerErrorDeg[j] = m_EulerSum[j] / n;
                all += s.JointPositionErrorCm[j];
            }
            foreach (var j in s_LowerBody) lower += s.JointPositionErrorCm[j];
            s.MeanJointPositionErrorCm = all / m_JointCount;
            s.LowerBodyPositionErrorCm = lower / s_LowerBody.Length;
            s.HipPositionErrorCm = 100 * m_HipSum / n;
            for (int d = 0; d < 3; d++) s.DeviceDistanceCm[d] = 100 * m_DeviceSum[d] / n;
            double rotE = 0, rotG = 0;
            for (int j = 0; j < m_JointCount; j++) { rotE += s.JointEulerErrorDeg[j]; rotG += s.JointGeodesicErrorDeg[j]; }
            s.MeanEulerErrorDeg = rotE / m_JointCount;
            s.MeanGeodesicErrorDeg = rotG / m_JointCount;
            s.JitterPredicted = m_JerkSamples == 0 ? 0 : m_PredictedJerkSum / m_JerkSamples;
            s.JitterTruth = m_JerkSamples == 0 ? 0 : m_TruthJerkSum / m_JerkSamples;
            return s;
        }
    }
}
