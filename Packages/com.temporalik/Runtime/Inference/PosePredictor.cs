#pragma warning disable CS0419 // TODO(docs): XML docs incomplete; being edited elsewhere (issue #19)
using System;
using System.IO;
using System.Numerics;
using System.Threading;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Inference
{
    /// <summary>
    /// Full-body poses from head and hand tracking with a Temporal IK model: one <see cref="Step"/> per model
    /// tick carries the recurrent state and updates <see cref="Pose"/>;
    /// <see cref="PredictRecording(TrackerRecording)"/> predicts a whole recording offline. The model's metadata is
    /// read and checked on load.
    /// </summary>
    /// <remarks>
    /// <para>Per tick: device poses → <see cref="TrackerInputGuard"/> (lost or non-finite devices held, flagged in
    /// <see cref="Tracking"/>) → calibration offsets (when set) → features → <see cref="LstmSession.Step"/> →
    /// decode → forward kinematics. Nothing in it allocates. Step at the model's <see cref="FrameRate"/>; for
    /// samples at any other rate use <see cref="FixedRateStepper"/>.</para>
    /// <para>Not thread-safe: use an instance from one thread at a time. Separate instances are independent and
    /// may run on separate threads. <see cref="Dispose"/> releases the ONNX Runtime bindings, tensors and session;
    /// every later call throws <see cref="ObjectDisposedException"/>. Dispose may come from another thread while a
    /// tick or a recording is running: it waits for that call to finish, so native memory is never freed under
    /// it.</para>
    /// <para>Never a NaN pose: inputs are guarded, and a tick whose network output is not finite keeps the
    /// previous pose, resets the recurrent state and counts in <see cref="ModelFaults"/>.</para>
    /// </remarks>
    public sealed partial class PosePredictor : IDisposable
    {
        readonly LstmSession m_Lstm;
        readonly IFeatureSet m_Features;
        readonly TrackerInputGuard m_Guard;
        readonly CanonicalPose m_Pose;
        readonly CanonicalPose m_Decoded;
        // 1 while a call into ONNX Runtime or Dispose runs: a Dispose from another thread waits for a running step
        // instead of freeing the session under it. An interlocked flag, not Monitor: nothing allocated, ever.
        int m_Busy;
        BodyCalibration m_Calibration;
        Skeleton m_Skeleton;
        float m_BodySize;
        BodyProportions m_Proportions;
        bool m_Disposed;

        /// <summary>Loads a model file.</summary>
        /// <param name="path">The .onnx file.</param>
        /// <param name="calibration">The wearer's calibration (device offsets, body size), or null for none
        /// yet.</param>
        /// <exception cref="ModelException">The model breaks the contract or its metadata cannot be
        /// honoured.</exception>
        public static PosePredictor Load(string path, BodyCalibration calibration = null) =>
            new PosePredictor(File.ReadAllBytes(path), Path.GetFileName(path), calibration);

        /// <summary>Loads a model held in memory (a Unity TextAsset's bytes, a download).</summary>
        /// <param name="model">The .onnx file's bytes.</param>
        /// <param name="modelName">A name for messages, e.g. the file name.</param>
        /// <param name="calibration">The wearer's calibration, or null: no device offsets, the model's reference body
        /// size.</param>
        /// <exception cref="ModelException">The model breaks the contract or its metadata cannot be
        /// honoured.</exception>
        /// <exception cref="OnnxRuntimeUnavailableException">ONNX Runtime's natives cannot be loaded here.</exception>
        public PosePredictor(byte[] model, string modelName = "model.onnx", BodyCalibration calibration = null)
        {
            m_Lstm = OnnxRuntimeNatives.Load(() => new LstmSession(model, modelName));
            try
            {
                Metadata = ModelDescription.Read(m_Lstm.Session, modelName);
                m_Features = Metadata.CreateFeatureSet();
                m_Guard = new TrackerInputGuard(Metadata.ReferenceBodySize);
                m_Skeleton = ReferenceSkeleton.Scale(Metadata.ReferenceSkeleton, Metadata.ReferenceBodySize);
                m_Pose = new CanonicalPose(m_Skeleton);
                m_Decoded = new CanonicalPose(m_Skeleton);
                m_BodySize = Metadata.ReferenceBodySize;
                m_Proportions = BodyProportions.Unknown;
                m_Features.Proportions = m_Proportions;
                Calibration = calibration;
            }
            catch
            {
                m_Lstm.Dispose();
                throw;
            }
        }

        /// <summary>The model's checked metadata.</summary>
        public ModelDescription Metadata { get; }

        /// <summary>Ticks per second the model must be stepped at.</summary>
        public double FrameRate => Metadata.FrameRate;

        /// <summary>Seconds between two model ticks.</summary>
        public double TickPeriod => 1.0 / Metadata.FrameRate;

        /// <summary>
        /// The wearer's calibration: device-to-joint offsets applied to every sample, and the body size
        /// (<see cref="BodyCalibration.BodySize"/>). Null: samples are used as joint poses and the body size is the
        /// model's reference. Setting it allocates (the scaled skeleton); do it at calibration time, not per frame.
        /// </summary>
        public BodyCalibration Calibration
        {
            get => m_Calibration;
            set
            {
                ThrowIfDisposed();
                m_Calibration = value;
                SetBody(value?.BodySize ?? Metadata.ReferenceBodySize, value?.Proportions ?? BodyProportions.Unknown);
            }
        }

        /// <summary>
        /// The wearer's proportions (arm span and hip height in head heights; from <see cref="Calibration"/>, 0 where
        /// not measured). A model that takes them
        /// (<see cref="ModelDescription.TakesProportions"/>) is fed them every tick and poses go on a skeleton of these
        /// proportions. Setting it allocates (the skeleton).
        /// </summary>
        public BodyProportions Proportions
        {
            get => m_Proportions;
            set
            {
                ThrowIfDisposed();
                SetBody(m_BodySize, value);
            }
        }

        /// <summary>
        /// The foot contact probabilities of the last tick; <see cref="FootContacts.Known"/> is false for a model
        /// without contact outputs.
        /// </summary>
        public FootContacts Contacts { get; private set; }

        /// <summary>
        /// The wearer's standing head height in metres: features are normalised by it and the skeleton is the
        /// model's reference scaled to it. Setting it allocates (the scaled skeleton).
        /// </summary>
        public float BodySize
        {
            get => m_BodySize;
            set
            {
                ThrowIfDisposed();
                SetBody(value, m_Proportions);
            }
        }

        void SetBody(float bodySize, BodyProportions proportions)
        {
            if (!Core.Features.BodySize.IsPlausible(bodySize))
                throw new ArgumentOutOfRangeException(nameof(bodySize), bodySize,
                    "body size (standing head height) must be between 0.5 and 3 metres");
            if (bodySize == m_BodySize && m_Features.BodySize == bodySize && proportions == m_Proportions
                && m_Skeleton != null)
                return;
            m_BodySize = bodySize;
            m_Proportions = proportions;
            m_Features.BodySize = bodySize;
            m_Features.Proportions = proportions;
            m_Guard.BodySize = bodySize;
            m_Skeleton = Metadata.SkeletonFor(bodySize, proportions);
            m_Pose.Skeleton = m_Skeleton;
            m_Decoded.Skeleton = m_Skeleton;
        }

        /// <summary>
        /// The skeleton poses are on: the model's reference skeleton scaled to <see cref="BodySize"/> (and shaped to
        /// <see cref="Proportions"/> for a model that takes them).
        /// </summary>
        public Skeleton Skeleton => m_Skeleton;

        /// <summary>
        /// The pose of the last tick (root position, local rotations, global positions and rotations, in runtime
        /// space). The same instance every tick, updated in place: copy what you keep.
        /// </summary>
        public CanonicalPose Pose
        {
            get
            {
                ThrowIfDisposed();
                return m_Pose;
            }
        }

        /// <summary>
        /// How each device's pose in the last tick was obtained (tracked, extrapolated, held, missing).
        /// </summary>
        public DeviceTracking Tracking { get; private set; }

        /// <summary>Ticks stepped since load or <see cref="Reset"/>.</summary>
        public long StepCount { get; private set; }

        /// <summary>
        /// Ticks whose network output was not finite (the previous pose was kept and the state reset).
        /// </summary>
        public long ModelFaults { get; private set; }

        /// <summary>
        /// Runs one model tick on a sample of the three devices (runtime space, device poses; the calibration's
        /// offsets turn them into joint poses). Updates <see cref="Pose"/> and <see cref="Tracking"/>.
        /// Samples should be <see cref="TickPeriod"/> apart; velocities are taken from their times.
        /// </summary>
        public void Step(in TrackerFrame frame)
        {
            Enter();
            try
            {
                ThrowIfDisposed();
                Prepare(frame, out var clean, out var tracking);
                StepPreparedEntered(clean, tracking);
            }
            finally
            {
                Exit();
            }
        }

        /// <summary>
        /// Forgets the motion so far: zero recurrent state, no previous tick, no last good device poses.
        /// </summary>
        public void Reset()
        {
            Enter();
            try
            {
                ThrowIfDisposed();
                m_Lstm.ResetState();
                m_Features.Reset();
                m_Guard.Reset();
                StepCount = 0;
                Tracking = default;
                Contacts = default;
            }
            finally
            {
                Exit();
            }
        }

        /// <summary>Releases the ONNX Runtime bindings, tensors and session, in that order. Safe to call twice, and
        /// from another thread while a step runs (it waits for the step).</summary>
        public void Dispose()
        {
            Enter();
            try
            {
                if (m_Disposed) return;
                m_Disposed = true;
                m_Lstm.Dispose();
            }
            finally
            {
                Exit();
            }
        }

        /// <summary>The guard, then the calibration offsets: the frame the features may see.</summary>
        internal void Prepare(in TrackerFrame raw, out TrackerFrame clean, out DeviceTracking tracking) =>
            Prepare(m_Guard, m_Calibration, raw, out clean, out tracking);

        // Guard first, so the offsets always meet finite poses with unit rotations (an offset applied through a
        // rotation of another length would scale it); a held device pose then gives its held joint pose.
        internal static void Prepare(TrackerInputGuard guard, BodyCalibration calibration, in TrackerFrame raw,
            out TrackerFrame clean, out DeviceTracking tracking)
        {
            if (calibration == null)
            {
                guard.Apply(raw, out clean, out tracking);
                return;
            }
            guard.Apply(raw, out var devices, out tracking);
            calibration.Apply(devices, out clean);
        }

        /// <summary>
        /// One tick on a frame that has been through <see cref="Prepare"/> (possibly resampled since).
        /// </summary>
        internal void StepPrepared(in TrackerFrame clean, DeviceTracking tracking)
        {
            Enter();
            try
            {
                StepPreparedEntered(clean, tracking);
            }
            finally
            {
                Exit();
            }
        }

        void StepPreparedEntered(in TrackerFrame clean, DeviceTracking tracking)
        {
            ThrowIfDisposed();
            m_Features.EncodeInput(clean, m_Lstm.Input);
            m_Lstm.Step();
            StepCount++;
            Tracking = tracking;
            var output = m_Lstm.Output;
            if (!AllFinite(output))
            {
                Fault();
                return;
            }
            m_Features.DecodeOutput(output, m_Decoded);
            if (!AllFinite(m_Decoded))
            {
                Fault();
                return;
            }
            CopyPose(m_Decoded, m_Pose);
            m_Features.DecodeContacts(output, out var contacts);
            Contacts = contacts;
        }

        void Fault()
        {
            // A non-finite state would poison every later tick: start over, keep showing the last good pose.
            ModelFaults++;
            m_Lstm.ResetState();
        }

        internal static void CopyPose(CanonicalPose from, CanonicalPose to)
        {
            to.RootPosition = from.RootPosition;
            Array.Copy(from.LocalRotations, to.LocalRotations, CanonicalSkeleton.JointCount);
            Array.Copy(from.GlobalPositions, to.GlobalPositions, CanonicalSkeleton.JointCount);
            Array.Copy(from.GlobalRotations, to.GlobalRotations, CanonicalSkeleton.JointCount);
        }

        static bool AllFinite(ReadOnlySpan<float> values)
        {
            float sum = 0;
            foreach (var v in values) sum += v * 0; // NaN or infinity times 0 is NaN; finite times 0 is 0
            return sum == 0;
        }

        static bool AllFinite(CanonicalPose pose)
        {
            float sum = 0;
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
            {
                var p = pose.GlobalPositions[j];
                var q = pose.GlobalRotations[j];
                sum += (p.X + p.Y + p.Z + q.X + q.Y + q.Z + q.W) * 0;
            }
            return sum == 0;
        }

        /// <summary>
        /// Waits until no other thread is in a step, a recording or Dispose (see m_Busy); not reentrant.
        /// </summary>
        void Enter()
        {
            var spin = new SpinWait();
            while (Interlocked.CompareExchange(ref m_Busy, 1, 0) != 0) spin.SpinOnce();
        }

        void Exit() => Volatile.Write(ref m_Busy, 0);

        /// <summary>The recurrent session, for tests that watch its state.</summary>
        internal LstmSession Lstm => m_Lstm;

        void ThrowIfDisposed()
        {
            if (m_Disposed) throw new ObjectDisposedException(nameof(PosePredictor));
        }
    }
}
