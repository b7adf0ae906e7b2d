using System;
using System.Numerics;
using TemporalIK.Core.Features;

namespace TemporalIK.Core.Evaluation
{
    /// <summary>
    /// Accumulates foot contact figures of an estimator against the mocap's contact labels
    /// (<see cref="FootContactLabels"/>), frame by frame over any number of motions: precision and recall of the
    /// estimator's foot contacts (a foot is in contact when its heel or toe is), the mean duration of its contacts
    /// (its foot locks), and foot skating while the truth is in contact (horizontal speed of each predicted foot joint
    /// on the frames its true joint is labelled planted, with the mocap's own speed on the same frames as the
    /// reference). Call <see cref="EndMotion"/> between motions. Allocates nothing per frame.
    /// </summary>
    public sealed class FootContactAccumulator
    {
        /// <summary>A foot's predicted contact probability above this counts as contact.</summary>
        public const float Threshold = 0.5f;

        const int k_Joints = FootContactLabels.JointCount;

        readonly double m_FrameRate;
        readonly Vector3[] m_PreviousPredicted = new Vector3[k_Joints];
        readonly Vector3[] m_PreviousTruth = new Vector3[k_Joints];
        readonly int[] m_OpenRun = new int[2];
        bool m_HasPrevious;
        long m_Frames, m_KnownFrames, m_TruePositive, m_FalsePositive, m_FalseNegative, m_TrueFootFrames;
        long m_Runs, m_RunFrames;
        double m_SkateSum, m_SkateTruthSum;
        long m_SkateSamples;

        /// <summary>
        /// An empty accumulator for motion sampled at <paramref name="frameRate"/> frames per second.
        /// </summary>
        public FootContactAccumulator(double frameRate)
        {
            if (!(frameRate > 0)) throw new ArgumentOutOfRangeException(nameof(frameRate));
            m_FrameRate = frameRate;
        }

        /// <summary>Number of frames added.</summary>
        public long FrameCount => m_Frames;

        /// <summary>Adds one frame.</summary>
        /// <param name="predictedPositions">The estimate's global joint positions, one per canonical joint.</param>
        /// <param name="truthPositions">The mocap's global joint positions, one per canonical joint.</param>
        /// <param name="truthLabels">The mocap's labels of this frame, <see cref="FootContactLabels.Joints"/>
        /// order.</param>
        /// <param name="predicted">The estimator's contacts (not <see cref="FootContacts.Known"/>: it has none; the
        /// frame then counts for skating only).</param>
        public void Add(ReadOnlySpan<Vector3> predictedPositions, ReadOnlySpan<Vector3> truthPositions,
            ReadOnlySpan<float> truthLabels, in FootContacts predicted)
        {
            if (truthLabels.Length < k_Joints)
                throw new ArgumentException($"expected {k_Joints} labels, got {truthLabels.Length}",
                    nameof(truthLabels));
            var joints = FootContactLabels.Joints;
            for (int i = 0; i < k_Joints; i++)
            {
                var p = predictedPositions[joints[i]];
                var t = truthPositions[joints[i]];
                if (m_HasPrevious && truthLabels[i] > 0.5f)
                {
                    m_SkateSum += Horizontal(p - m_PreviousPredicted[i]) * m_FrameRate;
                    m_SkateTruthSum += Horizontal(t - m_PreviousTruth[i]) * m_FrameRate;
                    m_SkateSamples++;
                }
                m_PreviousPredicted[i] = p;
                m_PreviousTruth[i] = t;
            }
            m_HasPrevious = true;
            m_Frames++;
            for (int side = 0; side < 2; side++)
            {
                bool truth = truthLabels[2 * side] > 0.5f || truthLabels[2 * side + 1] > 0.5f;
                if (truth) m_TrueFootFrames++;
                if (!predicted.Known) continue;
                bool contact = predicted.Foot(side) > Threshold;
                if (contact && truth) m_TruePositive++;
                else if (contact) m_FalsePositive++;
                else if (truth) m_FalseNegative++;
                if (contact) m_OpenRun[side]++;
                else CloseRun(side);
            }
            if (predicted.Known) m_KnownFrames++;
        }

        /// <summary>Ends the current motion: contacts still open end here, speeds start afresh.</summary>
        public void EndMotion()
        {
            CloseRun(0);
            CloseRun(1);
            m_HasPrevious = false;
        }

        /// <summary>The figures so far.</summary>
        public FootContactSummary Summarize()
        {
            long runs = m_Runs, runFrames = m_RunFrames;
            for (int side = 0; side < 2; side++)
            {
                if (m_OpenRun[side] == 0) continue;
                runs++;
                runFrames += m_OpenRun[side];
            }
            long predictedContacts = m_TruePositive + m_FalsePositive, trueContacts = m_TruePositive + m_FalseNegative;
            return new FootContactSummary
            {
                FrameCount = m_Frames,
                KnownFrameCount = m_KnownFrames,
                TrueContactFraction = m_Frames == 0 ? 0 : m_TrueFootFrames / (2.0 * m_Frames),
                PredictedContactFraction =
                    m_KnownFrames == 0 ? (double?)null : predictedContacts / (2.0 * m_KnownFrames),
                Precision = predictedContacts == 0 ? (double?)null : (double)m_TruePositive / predictedContacts,
                Recall = m_KnownFrames == 0 || trueContacts == 0
                    ? (double?)null
                    : (double)m_TruePositive / trueContacts,
                ContactCount = runs,
                MeanContactSeconds = runs == 0 ? (double?)null : runFrames / (double)runs / m_FrameRate,
                SkatingCmPerS = m_SkateSamples == 0 ? 0 : 100 * m_SkateSum / m_SkateSamples,
                SkatingTruthCmPerS = m_SkateSamples == 0 ? 0 : 100 * m_SkateTruthSum / m_SkateSamples,
            };
        }

        void CloseRun(int side)
        {
            if (m_OpenRun[side] == 0) return;
            m_Runs++;
            m_RunFrames += m_OpenRun[side];
            m_OpenRun[side] = 0;
        }

        static double Horizontal(Vector3 step) => Math.Sqrt((double)step.X * step.X + (double)step.Z * step.Z);
    }
}
