using System;
using System.IO;
using System.Numerics;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference.Batching;

namespace TemporalIK.Inference
{
    /// <summary>
    /// One avatar's live pipeline, the same for a single avatar (<c>TemporalIKDriver</c>) and for each avatar of a
    /// crowd (<see cref="AvatarSlot"/>): samples → buffer → fixed-rate ticks → guard → calibration → network → warm-up
    /// → post-processing → pose history → the pose for a display time.
    /// </summary>
    /// <remarks>
    /// <para><b>Input.</b> <see cref="AddSample"/> takes samples with the local time they arrived into a
    /// <see cref="TrackerJitterBuffer"/> (for a local source, the sample's own time and no delay: the buffer then only
    /// interpolates). <see cref="TakeSamples"/> reads a source's new samples into it and restarts the avatar when they
    /// begin a new motion (<see cref="TrackerSampleReader"/>). <see cref="SetInput"/> sets the frame of the next tick
    /// directly instead.</para>
    /// <para><b>Ticks.</b> Every tick (a multiple of <see cref="TickPeriod"/> in the local clock): the buffer's frame
    /// for that time → <see cref="TrackerInputGuard"/> (lost or non-finite devices extrapolated, then held) → the
    /// calibration's device offsets → features → the network (its own session when this pipeline is alone, a row of
    /// the batched call in a crowd) → <see cref="Prediction"/>. Then <see cref="Pose"/>, what to show: the rest pose
    /// under the head for <see cref="WarmUpHoldTicks"/>, faded into the prediction over <see cref="WarmUpFadeTicks"/>
    /// (the recurrent state starts from zero); One Euro <see cref="Smoothing"/> unless the post-processor smooths;
    /// after the warm-up the <see cref="PostProcessor"/> (head and hands pinned to this tick's guarded, calibrated
    /// device poses, feet grounded). The shown poses of the last ticks are kept;
    /// <see cref="Evaluate(double, CanonicalPose)"/> interpolates them one tick behind the display time, so the
    /// network's output is never extrapolated.</para>
    /// <para>Alone (made from a model), the pipeline steps itself: <see cref="Advance"/> or <see cref="FollowSource"/>
    /// every frame. In a crowd its <see cref="BatchPosePredictor"/> steps it. Either way the same frames give the same
    /// poses (the batched call may differ by float rounding, well under 1e-5 m). A tick and a frame allocate nothing;
    /// loading, a calibration and a new body size do. Not thread-safe.</para>
    /// </remarks>
    public sealed class LivePosePipeline : IDisposable
    {
        const int k_Joints = CanonicalSkeleton.JointCount;
        const int k_SamplesPerRead = 16;

        readonly BatchPosePredictor m_Crowd;   // the crowd stepping it, or null when it steps itself
        readonly LstmSession m_Lstm;           // its own network when alone
        readonly IFeatureSet m_Features;
        readonly TrackerInputGuard m_Guard;
        readonly OneEuroPoseFilter m_Filter;
        readonly PoseProcessor m_Processor;
        readonly TrackerJitterBuffer m_Buffer;
        readonly TrackerSampleReader m_Reader = new TrackerSampleReader();
        readonly TrackerFrame[] m_Read = new TrackerFrame[k_SamplesPerRead];
        readonly CanonicalPose m_Decoded;
        readonly CanonicalPose m_Prediction;
        readonly CanonicalPose m_Shown;
        readonly PoseHistory m_History;
        readonly Skeleton m_ReferenceSkeleton;

        BodyCalibration m_Calibration;
        float m_BodySize;
        BodyProportions m_Proportions;
        FootContacts m_Contacts;
        Skeleton m_Skeleton;
        Vector3 m_RestHeadFromHips;

        TrackerFrame m_Pending;
        DeviceTracking m_PendingTracking;
        bool m_HasPending;
        bool m_PendingPrepared;
        TrackerPose m_HeadJoint;     // the head joint pose fed in the last tick (where the warm-up rest pose stands)
        TrackerFrame m_Joints;       // the joint poses fed in the last tick (what post-processing pins to)
        bool m_PostProcessing, m_Processed;
        double m_LastInputTime;
        bool m_Smoothing;
        int m_HoldTicks, m_FadeTicks;

        TickSchedule m_Schedule;
        int m_MaxCatchUpTicks = BatchPosePredictor.DefaultMaxCatchUpTicks;

        TPoseCapture m_Capture;
        TPoseCalibrationSettings m_CaptureSettings;
        bool m_Disposed;

        /// <summary>Loads a model file for one avatar that steps itself.</summary>
        /// <exception cref="ModelException">The model breaks the contract or its metadata cannot be
        /// honoured.</exception>
        /// <exception cref="OnnxRuntimeUnavailableException">ONNX Runtime's native library cannot be loaded
        /// here.</exception>
        public static LivePosePipeline Load(string path, AvatarSettings? settings = null,
            BodyCalibration calibration = null) =>
            new LivePosePipeline(File.ReadAllBytes(path), Path.GetFileName(path), settings, calibration);

        /// <summary>One avatar that steps itself, from a model held in memory (a Unity asset's bytes).</summary>
        /// <param name="model">The .onnx file's bytes.</param>
        /// <param name="modelName">A name for messages, e.g. the file name.</param>
        /// <param name="settings">Warm-up, smoothing, post-processing and buffer; <see cref="AvatarSettings.Default"/>
        /// when null.</param>
        /// <param name="calibration">The wearer's calibration, or null: no device offsets, the model's reference body
        /// size.</param>
        /// <exception cref="ModelException">The model breaks the contract or its metadata cannot be
        /// honoured.</exception>
        /// <exception cref="OnnxRuntimeUnavailableException">ONNX Runtime's native library cannot be loaded
        /// here.</exception>
        public LivePosePipeline(byte[] model, string modelName = "model.onnx", AvatarSettings? settings = null,
            BodyCalibration calibration = null)
        {
            if (model == null) throw new ArgumentNullException(nameof(model));
            var s = settings ?? AvatarSettings.Default;
            s.Validate();
            m_Lstm = OnnxRuntimeNatives.Load(() => new LstmSession(model, modelName));
            try
            {
                Metadata = ModelDescription.Read(m_Lstm.Session, modelName);
                m_ReferenceSkeleton = ReferenceSkeleton.Scale(Metadata.ReferenceSkeleton, Metadata.ReferenceBodySize);
                m_Features = Metadata.CreateFeatureSet();
                m_Guard = new TrackerInputGuard(Metadata.ReferenceBodySize);
                m_Filter = new OneEuroPoseFilter(k_Joints);
                m_Processor = new PoseProcessor(PoseProcessorSettings.Default);
                m_Buffer = new TrackerJitterBuffer(s.BufferCapacity);
                m_Decoded = new CanonicalPose(m_ReferenceSkeleton);
                m_Prediction = new CanonicalPose(m_ReferenceSkeleton);
                m_Shown = new CanonicalPose(m_ReferenceSkeleton);
                m_History = new PoseHistory(m_ReferenceSkeleton);
                InitialiseBody();
                Apply(s, calibration);
            }
            catch
            {
                m_Lstm.Dispose();
                throw;
            }
        }

        /// <summary>An avatar of <paramref name="crowd"/>, which steps it; its buffers are made now, once.</summary>
        internal LivePosePipeline(BatchPosePredictor crowd, ModelDescription metadata, Skeleton referenceSkeleton)
        {
            m_Crowd = crowd;
            Metadata = metadata;
            m_ReferenceSkeleton = referenceSkeleton;
            m_Features = metadata.CreateFeatureSet();
            m_Guard = new TrackerInputGuard(metadata.ReferenceBodySize);
            m_Filter = new OneEuroPoseFilter(k_Joints);
            m_Processor = new PoseProcessor(PoseProcessorSettings.Default);
            m_Buffer = new TrackerJitterBuffer(AvatarSettings.Default.BufferCapacity);
            m_Decoded = new CanonicalPose(referenceSkeleton);
            m_Prediction = new CanonicalPose(referenceSkeleton);
            m_Shown = new CanonicalPose(referenceSkeleton);
            m_History = new PoseHistory(referenceSkeleton);
            InitialiseBody();
        }

        /// <summary>
        /// Raised when a T-pose capture (<see cref="BeginCalibration"/>) succeeds; the pipeline already uses the
        /// result.
        /// </summary>
        public event Action<BodyCalibration> Calibrated;

        /// <summary>Raised when a T-pose capture fails, with what the user should fix.</summary>
        public event Action<string> CalibrationFailed;

        /// <summary>The model's checked metadata.</summary>
        public ModelDescription Metadata { get; }

        /// <summary>Ticks per second the model runs at.</summary>
        public double FrameRate => Metadata.FrameRate;

        /// <summary>Seconds between two model ticks.</summary>
        public double TickPeriod => 1.0 / Metadata.FrameRate;

        /// <summary>
        /// How far behind the display time <see cref="Evaluate(double, CanonicalPose)"/> shows the body: one tick.
        /// </summary>
        public double AddedLatency => TickPeriod;

        /// <summary>
        /// Whether the pipeline steps itself (made from a model) rather than being stepped by a crowd.
        /// </summary>
        public bool IsStandalone => m_Crowd == null;

        /// <summary>
        /// The avatar's calibration (device offsets, body size), or null: devices count as joints and the body is the
        /// model's reference size. Setting it applies from the next tick (the motion goes on); a body size not seen
        /// before allocates its scaled skeleton.
        /// </summary>
        public BodyCalibration Calibration
        {
            get => m_Calibration;
            set
            {
                ThrowIfDisposed();
                m_Calibration = value;
                SetBody(value);
            }
        }

        /// <summary>
        /// The avatar's proportions (arm span and hip height in head heights): the calibration's where measured, else 0
        /// (unknown). A model that takes them is fed them, and poses go on a skeleton of them.
        /// </summary>
        public BodyProportions Proportions
        {
            get => m_Proportions;
            set
            {
                ThrowIfDisposed();
                SetBodySize(m_BodySize, value);
            }
        }

        /// <summary>
        /// The network's foot contact probabilities of the last tick (<see cref="FootContacts.Known"/> false for a
        /// model without contact outputs).
        /// </summary>
        public FootContacts Contacts => m_Contacts;

        /// <summary>
        /// The avatar's standing head height in metres (features are normalised by it; the skeleton is scaled to it).
        /// </summary>
        public float BodySize
        {
            get => m_BodySize;
            set
            {
                ThrowIfDisposed();
                SetBodySize(value, m_Proportions);
            }
        }

        /// <summary>
        /// The skeleton of the avatar's poses: the model's reference scaled to <see cref="BodySize"/>.
        /// </summary>
        public Skeleton Skeleton => m_Skeleton;

        /// <summary>
        /// The network's pose of the last tick (runtime space); the rest pose before the first. Updated in place.
        /// </summary>
        public CanonicalPose Prediction => m_Prediction;

        /// <summary>
        /// The pose to show for the last tick: warm-up, smoothing and post-processing applied to
        /// <see cref="Prediction"/>. Updated in place.
        /// </summary>
        public CanonicalPose Pose => m_Shown;

        /// <summary>How each device's pose in the last tick was obtained.</summary>
        public DeviceTracking Tracking { get; private set; }

        /// <summary>
        /// Ticks the model has run for this avatar since it started (or since <see cref="Restart"/>).
        /// </summary>
        public long StepCount { get; private set; }

        /// <summary>
        /// Ticks whose network output was not finite (the previous pose kept, the recurrent state reset).
        /// </summary>
        public long ModelFaults { get; private set; }

        /// <summary>Whether the avatar has had its first tick of input (before it, nothing runs for it).</summary>
        public bool HasStarted { get; private set; }

        /// <summary>
        /// 0 while the rest pose is held, rising to 1 over the fade; 1 once the prediction is shown as it is.
        /// </summary>
        public float WarmUpWeight { get; private set; }

        /// <summary>Ticks after a start that show the rest pose under the head.</summary>
        public int WarmUpHoldTicks
        {
            get => m_HoldTicks;
            set => m_HoldTicks = value >= 0 ? value
                : throw new ArgumentOutOfRangeException(nameof(value), value, "must not be negative");
        }

        /// <summary>Ticks after the hold over which the shown pose blends into the prediction.</summary>
        public int WarmUpFadeTicks
        {
            get => m_FadeTicks;
            set => m_FadeTicks = value >= 0 ? value
                : throw new ArgumentOutOfRangeException(nameof(value), value, "must not be negative");
        }

        /// <summary>
        /// Whether the shown pose is smoothed by <see cref="Filter"/> (One Euro per joint, once per tick). When
        /// <see cref="PostProcessing"/> is on with its own smoothing stage, that stage smooths instead.
        /// </summary>
        public bool Smoothing
        {
            get => m_Smoothing;
            set
            {
                if (value != m_Smoothing) m_Filter.Reset();
                m_Smoothing = value;
            }
        }

        /// <summary>
        /// Whether the shown pose goes through <see cref="PostProcessor"/> after the warm-up (its settings say which
        /// stages: smoothing in the headset's frame, head and hands pinned to the devices, feet grounded).
        /// </summary>
        public bool PostProcessing
        {
            get => m_PostProcessing;
            set
            {
                if (value != m_PostProcessing)
                {
                    m_Processor.Reset();
                    m_Processed = false;
                }
                m_PostProcessing = value;
            }
        }

        /// <summary>The post-processing stages (settings, foot contact state), run once per tick.</summary>
        public PoseProcessor PostProcessor => m_Processor;

        /// <summary>The One Euro smoothing filter (cut-off, beta), run once per tick.</summary>
        public OneEuroPoseFilter Filter => m_Filter;

        /// <summary>
        /// The sample buffer: interpolation delay, clock, and the counts of late, duplicate and missing samples.
        /// </summary>
        public TrackerJitterBuffer Buffer => m_Buffer;

        /// <summary>
        /// True once a tick has run since the start, so <see cref="Evaluate(double, CanonicalPose)"/> has a pose to
        /// give.
        /// </summary>
        public bool HasPose => m_History.HasPose;

        /// <summary>Time of the latest tick, in the local clock (NaN before the first).</summary>
        public double LatestTickTime => m_History.LatestTime;

        /// <summary>Model ticks this pipeline ran for itself (<see cref="Advance"/>, <see cref="Step()"/>).</summary>
        public long Ticks { get; private set; }

        /// <summary>
        /// Ticks <see cref="Advance"/> did not run because a pause exceeded <see cref="MaxCatchUpTicks"/>.
        /// </summary>
        public long SkippedTicks { get; private set; }

        /// <summary>
        /// Most ticks one <see cref="Advance"/> runs after a pause (default 25, half a second at 50 Hz).
        /// </summary>
        public int MaxCatchUpTicks
        {
            get => m_MaxCatchUpTicks;
            set => m_MaxCatchUpTicks = value >= 1 ? value
                : throw new ArgumentOutOfRangeException(nameof(value), value, "must be at least 1");
        }

        /// <summary>Whether a T-pose is being captured.</summary>
        public bool IsCalibrating => m_Capture != null;

        /// <summary>How much of the T-pose hold is done, 0..1.</summary>
        public float CalibrationProgress => m_Capture?.Progress ?? 0f;

        // ---- input ----

        /// <summary>
        /// A sample of the three devices (device poses in runtime space, its time in the sender's clock) that arrived
        /// at <paramref name="arrivalTime"/> in the local clock ticks are stepped with; for a local source whose clock
        /// is that clock, its own time. Returns false when it was dropped (late, or no finite time). A T-pose capture
        /// in progress sees it too.
        /// </summary>
        public bool AddSample(in TrackerFrame sample, double arrivalTime)
        {
            ThrowIfDisposed();
            if (m_Capture != null) Capture(sample);
            return m_Buffer.Add(sample, arrivalTime);
        }

        /// <summary>
        /// Reads the samples of <paramref name="source"/> that are new since the last call into the buffer, each
        /// arriving at <paramref name="arrivalTime"/>, or at its own time when NaN (a local source whose clock ticks
        /// are stepped with). When they begin a new motion (another source, a discontinuity, a clock that went back:
        /// see <see cref="TrackerSampleReader"/>) the avatar is restarted first. Returns how many samples were taken.
        /// Allocates nothing.
        /// </summary>
        public int TakeSamples(ITrackerSampleSource source, double arrivalTime = double.NaN)
        {
            ThrowIfDisposed();
            if (m_Reader.Begin(source)) Restart();
            int taken = 0, n;
            while ((n = m_Reader.Read(m_Read)) > 0)
            {
                for (int i = 0; i < n; i++)
                    AddSample(m_Read[i], double.IsNaN(arrivalTime) ? m_Read[i].Time : arrivalTime);
                taken += n;
            }
            return taken;
        }

        /// <summary>
        /// Time of the latest sample <see cref="TakeSamples"/> took, in the source's clock (−∞ before the first).
        /// </summary>
        public double LatestSampleTime => m_Reader.LastTime;

        /// <summary>
        /// A single avatar's frame, from a local source whose clock is the display clock (XR devices, a recording
        /// played back): takes its new samples (<see cref="TakeSamples"/>), runs the ticks due by the latest one
        /// (<see cref="Advance"/>) and gives the pose for it (<see cref="Evaluate(double, CanonicalPose)"/>: one tick
        /// back, interpolated). Returns false, leaving <paramref name="pose"/> as it was, while there is no pose.
        /// </summary>
        public bool FollowSource(ITrackerSampleSource source, CanonicalPose pose)
        {
            if (pose == null) throw new ArgumentNullException(nameof(pose));
            TakeSamples(source);
            if (!m_Reader.HasSample) return false;
            double latest = m_Reader.LastTime;
            Advance(latest);
            return Evaluate(latest, pose);
        }

        /// <summary>
        /// The device sample for the next tick, bypassing the buffer (as for <see cref="PosePredictor.Step"/>: samples
        /// one tick period apart). A second call before the tick replaces the first.
        /// </summary>
        public void SetInput(in TrackerFrame frame)
        {
            ThrowIfDisposed();
            if (m_Capture != null) Capture(frame);
            m_Pending = frame;
            m_HasPending = true;
            m_PendingPrepared = false;
        }

        // ---- stepping (alone) ----

        /// <summary>
        /// Runs every tick due by <paramref name="localTime"/> (multiples of <see cref="TickPeriod"/> in the clock the
        /// arrival times use), each with the buffer's frame for its time unless <see cref="SetInput"/> set one.
        /// After a pause longer than <see cref="MaxCatchUpTicks"/> ticks only that many run. Returns how many ran.
        /// </summary>
        /// <exception cref="InvalidOperationException">The pipeline is a crowd avatar's: its predictor steps
        /// it.</exception>
        public int Advance(double localTime)
        {
            ThrowIfNotStandalone();
            if (double.IsNaN(localTime) || double.IsInfinity(localTime))
                throw new ArgumentOutOfRangeException(nameof(localTime), localTime, "the local time must be finite");
            double period = TickPeriod;
            int due = m_Schedule.Take(localTime, period, m_MaxCatchUpTicks, out long first, out long skipped);
            SkippedTicks += skipped;
            for (int k = 0; k < due; k++)
            {
                double tickTime = (first + k) * period;
                PullFromBuffer(tickTime);
                Step(tickTime);
            }
            return due;
        }

        /// <summary>
        /// One tick now with the input set by <see cref="SetInput"/>, stamped <see cref="Ticks"/> ×
        /// <see cref="TickPeriod"/>.
        /// </summary>
        public void Step() => Step(Ticks * TickPeriod);

        /// <summary>
        /// One tick with the input set by <see cref="SetInput"/> (none, once started: lost tracking, which the guard
        /// extrapolates and then holds). Before any input nothing runs.
        /// </summary>
        /// <param name="tickTime">The tick's time in the clock <see cref="Evaluate(double, CanonicalPose)"/> is called
        /// with.</param>
        public void Step(double tickTime)
        {
            ThrowIfNotStandalone();
            Ticks++;
            if (!Encode(m_Lstm.Input, out bool startsNow)) return;
            if (startsNow) m_Lstm.ResetState();
            m_Lstm.Step();
            if (!Decode(m_Lstm.Output, tickTime)) m_Lstm.ResetState(); // a non-finite state would poison later ticks
        }

        // ---- output ----

        /// <summary>
        /// The shown pose at <paramref name="displayTime"/> minus one tick, interpolated between the two tick poses
        /// around that time (root position lerped, rotations slerped, never extrapolated). Returns false, leaving
        /// <paramref name="pose"/> as it was, before the first tick.
        /// </summary>
        /// <param name="displayTime">The time the frame will be shown, in the local clock.</param>
        /// <param name="pose">Receives the pose; it is switched to this avatar's skeleton if on another.</param>
        /// <param name="tracking">The device statuses of the nearer of the two ticks.</param>
        public bool Evaluate(double displayTime, CanonicalPose pose, out DeviceTracking tracking)
        {
            if (pose == null) throw new ArgumentNullException(nameof(pose));
            return m_History.Evaluate(displayTime - TickPeriod, pose, out tracking);
        }

        /// <summary>
        /// The shown pose at a display time (see <see cref="Evaluate(double, CanonicalPose, out DeviceTracking)"/>).
        /// </summary>
        public bool Evaluate(double displayTime, CanonicalPose pose) => Evaluate(displayTime, pose, out _);

        /// <summary>
        /// Forgets the motion (zero recurrent state, no previous tick, empty buffer, no poses; the warm-up starts
        /// again), e.g. after a teleport or when a source starts a new motion. The calibration stays.
        /// </summary>
        public void Restart()
        {
            ThrowIfDisposed();
            ResetMotion();
            m_Buffer.Clear();
            // Alone, the clock may be the source's own, which a new motion may start again from anywhere.
            if (IsStandalone) m_Schedule.Reset();
        }

        // ---- calibration ----

        /// <summary>
        /// Starts a T-pose capture on the samples that come in: once the user has held still for
        /// <paramref name="holdSeconds"/>, the devices' mean pose is calibrated, used at once (the motion restarts on
        /// the new body), and <see cref="Calibrated"/> or <see cref="CalibrationFailed"/> is raised.
        /// </summary>
        public void BeginCalibration(double holdSeconds = 1.0, float tolerance = 0.03f,
            TPoseCalibrationSettings? settings = null)
        {
            ThrowIfDisposed();
            m_Capture = new TPoseCapture(holdSeconds, tolerance);
            m_CaptureSettings = settings ?? TPoseCalibrationSettings.Default;
        }

        /// <summary>Abandons a T-pose capture.</summary>
        public void CancelCalibration() => m_Capture = null;

        /// <summary>
        /// Releases the model session of a pipeline that steps itself (a crowd avatar's belongs to its predictor). Safe
        /// to call twice.
        /// </summary>
        public void Dispose()
        {
            if (m_Disposed || !IsStandalone) return;
            m_Disposed = true;
            m_Lstm.Dispose();
        }

        /// <inheritdoc/>
        public override string ToString() =>
            $"live pose pipeline ({StepCount} ticks, {(IsStandalone ? "alone" : "in a crowd")})";

        // ---- driven by the stepping owner (itself, or BatchPosePredictor) ----

        /// <summary>
        /// Sets what the avatar starts with and forgets everything of a previous one (a crowd slot's join).
        /// </summary>
        internal void Apply(in AvatarSettings settings, BodyCalibration calibration)
        {
            m_HoldTicks = settings.WarmUpHoldTicks;
            m_FadeTicks = settings.WarmUpFadeTicks;
            m_Smoothing = settings.Smoothing;
            m_PostProcessing = settings.PostProcessing;
            if (settings.PostProcessing) m_Processor.Settings = settings.PostProcessingSettings;
            m_Filter.MinCutoff = settings.SmoothingMinCutoff;
            m_Filter.Beta = settings.SmoothingBeta;
            m_Buffer.InterpolationDelay = settings.InterpolationDelay;
            m_Buffer.MaxInterpolationGap = settings.MaxInterpolationGap;
            m_Buffer.Clear();
            m_Reader.Forget();
            m_Capture = null;
            m_Calibration = calibration;
            SetBody(calibration);
            ResetMotion();
        }

        /// <summary>A crowd slot's avatar left: nothing of it is kept.</summary>
        internal void Release()
        {
            m_HasPending = false;
            m_Calibration = null;
            m_Capture = null;
            m_Reader.Forget();
        }

        /// <summary>The buffer's frame for a tick, unless input was set directly.</summary>
        internal void PullFromBuffer(double tickTime)
        {
            if (m_HasPending || !m_Buffer.Sample(tickTime, out var frame)) return;
            // the avatar's own clock: even steps for velocities
            if (HasStarted) frame.Time = m_LastInputTime + TickPeriod;
            m_Pending = frame;
            m_HasPending = true;
            m_PendingPrepared = false;
        }

        /// <summary>
        /// For offline prediction: a frame that has been through the guard and the calibration already.
        /// </summary>
        internal void SetPreparedInput(in TrackerFrame clean, DeviceTracking tracking)
        {
            m_Pending = clean;
            m_PendingTracking = tracking;
            m_HasPending = true;
            m_PendingPrepared = true;
        }

        internal TrackerInputGuard Guard => m_Guard;

        /// <summary>
        /// Encodes this tick's input into the avatar's row. Returns false when the avatar has not started and has no
        /// input (nothing runs for it); <paramref name="startsNow"/> is true on its first tick (its state must be
        /// zeroed).
        /// </summary>
        internal bool Encode(Span<float> row, out bool startsNow)
        {
            startsNow = false;
            if (!m_HasPending)
            {
                if (!HasStarted) return false;
                // No sample for this tick: every device lost, so the guard extrapolates and then holds.
                m_Pending = default;
                m_Pending.Time = m_LastInputTime + TickPeriod;
                m_PendingPrepared = false;
            }
            if (!HasStarted)
            {
                HasStarted = true;
                startsNow = true;
            }
            TrackerFrame clean;
            DeviceTracking tracking;
            if (m_PendingPrepared)
            {
                clean = m_Pending;
                tracking = m_PendingTracking;
            }
            else
            {
                // Guard first, so the offsets always meet finite poses with unit rotations (as PosePredictor does).
                PosePredictor.Prepare(m_Guard, m_Calibration, m_Pending, out clean, out tracking);
            }
            m_HasPending = false;
            m_LastInputTime = clean.Time;
            m_HeadJoint = clean.Head;
            m_Joints = clean;
            Tracking = tracking;
            m_Features.EncodeInput(clean, row);
            return true;
        }

        /// <summary>
        /// Decodes the avatar's output of the tick and shows it. Returns false on a fault (the caller zeroes the
        /// state).
        /// </summary>
        internal bool Decode(ReadOnlySpan<float> output, double tickTime)
        {
            StepCount++;
            bool ok = AllFinite(output);
            m_Contacts = default;
            if (ok)
            {
                m_Features.DecodeOutput(output, m_Decoded);
                m_Features.DecodeContacts(output, out m_Contacts);
                ok = AllFinite(m_Decoded);
            }
            if (ok) PosePredictor.CopyPose(m_Decoded, m_Prediction);
            else ModelFaults++;
            Present(tickTime);
            return ok;
        }

        // The shown pose of the tick: rest pose under the head fading into the prediction, smoothed, post-processed;
        // into the history.
        void Present(double tickTime)
        {
            long hold = m_HoldTicks;
            float weight = StepCount <= hold ? 0f
                : m_FadeTicks == 0 ? 1f
                : Math.Min(1f, (float)(StepCount - hold) / m_FadeTicks);
            WarmUpWeight = weight;
            var shown = m_Shown;
            if (weight >= 1f)
            {
                PosePredictor.CopyPose(m_Prediction, shown);
            }
            else
            {
                // The rest pose facing the head's heading, its Head joint on the head joint fed in.
                var yaw = Heading.FromHead(m_HeadJoint.Position, m_HeadJoint.Rotation).Rotation;
                var restRoot = m_HeadJoint.Position - Vector3.Transform(m_RestHeadFromHips, yaw);
                var locals = shown.LocalRotations;
                var predicted = m_Prediction.LocalRotations;
                locals[0] = Quaternion.Normalize(Quaternion.Slerp(yaw, predicted[0], weight));
                for (int j = 1; j < k_Joints; j++)
                    locals[j] = weight <= 0f
                        ? Quaternion.Identity
                        : Quaternion.Normalize(Quaternion.Slerp(Quaternion.Identity, predicted[j], weight));
                shown.RootPosition = Vector3.Lerp(restRoot, m_Prediction.RootPosition, weight);
                shown.ComputeGlobals();
            }
            float period = (float)TickPeriod;
            // One smoothing: the post-processor's own stage when it runs one, the One Euro filter otherwise.
            if (m_Smoothing && !(m_PostProcessing && m_Processor.Settings.Smoothing))
            {
                var root = shown.RootPosition;
                m_Filter.Apply(ref root, shown.LocalRotations, period);
                shown.RootPosition = root;
                shown.ComputeGlobals();
            }
            // After the warm-up only: the rest pose under the head is no body to pin or ground.
            if (m_PostProcessing && weight >= 1f)
            {
                m_Processor.Process(shown, m_Joints, m_Processed ? period : 0f, m_Contacts);
                m_Processed = true;
            }
            m_History.Push(shown, m_Skeleton, tickTime, Tracking);
        }

        void Capture(in TrackerFrame sample)
        {
            if (!m_Capture.Add(sample)) return;
            var mean = m_Capture.Average();
            m_Capture = null;
            BodyCalibration result;
            try
            {
                result = TPoseCalibration.Calibrate(mean, m_CaptureSettings);
            }
            catch (CalibrationException e)
            {
                CalibrationFailed?.Invoke(e.Message);
                return;
            }
            Calibration = result;
            Restart(); // the recurrent state and the filters followed another body
            Calibrated?.Invoke(result);
        }

        void InitialiseBody()
        {
            m_Skeleton = m_ReferenceSkeleton;
            m_BodySize = Metadata.ReferenceBodySize;
            m_Proportions = BodyProportions.Unknown;
            m_Features.BodySize = m_BodySize;
            m_Features.Proportions = m_Proportions;
            m_RestHeadFromHips = RestHeadFromHips(m_Skeleton);
        }

        void ResetMotion()
        {
            m_Features.Reset();
            m_Guard.Reset();
            m_Filter.Reset();
            m_Processor.Reset();
            m_Processed = false;
            m_HasPending = false;
            HasStarted = false;
            StepCount = 0;
            ModelFaults = 0;
            Tracking = default;
            WarmUpWeight = 0f;
            m_History.Clear();
            m_LastInputTime = 0;
            ResetPose(m_Prediction);
            ResetPose(m_Shown);
        }

        void ResetPose(CanonicalPose pose)
        {
            for (int j = 0; j < k_Joints; j++) pose.LocalRotations[j] = Quaternion.Identity;
            pose.RootPosition = m_Skeleton.RestOffsets[0];
            pose.ComputeGlobals();
        }

        void SetBody(BodyCalibration calibration)
        {
            SetBodySize(calibration?.BodySize ?? Metadata.ReferenceBodySize,
                calibration?.Proportions ?? BodyProportions.Unknown);
        }

        void SetBodySize(float value, BodyProportions proportions)
        {
            if (!Core.Features.BodySize.IsPlausible(value))
                throw new ArgumentOutOfRangeException(nameof(value), value,
                    "body size (standing head height) must be between 0.5 and 3 metres");
            if (value == m_BodySize && m_Features.BodySize == value && proportions == m_Proportions) return;
            m_BodySize = value;
            m_Proportions = proportions;
            m_Features.BodySize = value;
            m_Features.Proportions = proportions;
            m_Guard.BodySize = value;
            m_Skeleton = m_Crowd != null ? m_Crowd.SkeletonFor(value, proportions)
                : value == Metadata.ReferenceBodySize && !Metadata.ShapesSkeleton(proportions) ? m_ReferenceSkeleton
                : Metadata.SkeletonFor(value, proportions);
            m_RestHeadFromHips = RestHeadFromHips(m_Skeleton);
            m_Decoded.Skeleton = m_Skeleton;
            m_Prediction.Skeleton = m_Skeleton;
            m_Shown.Skeleton = m_Skeleton;
        }

        // The Head joint's offset from the Hips in the rest pose, in the hips' frame.
        static Vector3 RestHeadFromHips(Skeleton skeleton)
        {
            var offset = Vector3.Zero;
            for (int j = CanonicalSkeleton.Head; j > 0; j = skeleton.Parents[j]) offset += skeleton.RestOffsets[j];
            return offset;
        }

        static bool AllFinite(ReadOnlySpan<float> values)
        {
            float sum = 0;
            foreach (var v in values) sum += v * 0; // NaN or infinity times 0 is NaN
            return sum == 0;
        }

        static bool AllFinite(CanonicalPose pose)
        {
            float sum = 0;
            for (int j = 0; j < k_Joints; j++)
            {
                var p = pose.GlobalPositions[j];
                var q = pose.GlobalRotations[j];
                sum += (p.X + p.Y + p.Z + q.X + q.Y + q.Z + q.W) * 0;
            }
            return sum == 0;
        }

        void ThrowIfNotStandalone()
        {
            ThrowIfDisposed();
            if (!IsStandalone)
                throw new InvalidOperationException(
                    "this pipeline is an avatar of a BatchPosePredictor, which steps it: " +
                    "call the predictor's Advance or Step");
        }

        void ThrowIfDisposed()
        {
            if (m_Disposed) throw new ObjectDisposedException(nameof(LivePosePipeline));
        }
    }
}
