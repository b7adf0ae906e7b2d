using System;
using System.IO;
using Microsoft.ML.OnnxRuntime;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Inference.Batching
{
    /// <summary>
    /// Full-body poses for many avatars at once (the remote players of a multiplayer session): every model tick runs
    /// one ONNX Runtime call for all of them, each avatar (<see cref="AvatarSlot"/>) with its own recurrent state,
    /// calibration and body size, features, lost-tracking guard, network buffer and clock, warm-up and smoothing.
    /// Avatars <see cref="Join"/> and <see cref="Leave"/> at any time without disturbing the others.
    /// </summary>
    /// <remarks>
    /// <para>Stepping: either set each avatar's frame (<see cref="AvatarSlot.SetInput"/>) and call <see cref="Step()"/>
    /// once per tick at <see cref="FrameRate"/>, or give avatars network samples (<see cref="AvatarSlot.AddSample"/>)
    /// and call <see cref="Advance"/> with the local time every frame: it runs the ticks that are due, each avatar's
    /// input played out of its <see cref="AvatarSlot.Buffer"/>.</para>
    /// <para>Cost: one call runs as many rows as the smallest of 1, 2, 4, 8, ... (up to <see cref="Capacity"/>) that
    /// holds the avatars present, so a half-empty lobby does not pay for its empty seats. Avatars keep the rows
    /// <c>0 .. Count − 1</c>: when one leaves, the last moves into its row (its state is copied exactly). Each size has
    /// its own bound tensors, made at construction; moving between sizes copies the state. So a join or a leave
    /// allocates nothing (except the scaled skeleton of a body size not seen before), and a tick allocates
    /// nothing.</para>
    /// <para>Every avatar gives exactly what a <see cref="PosePredictor"/> stepped alone on the same frames gives
    /// (up to float rounding in the batched matrix products: well under 1e-5 m, tested over 10,000 ticks).</para>
    /// <para>Not thread-safe: one thread steps it and calls its avatars. <see cref="Dispose"/> releases the bindings
    /// and tensors of every size, then the session; later calls throw <see cref="ObjectDisposedException"/>.</para>
    /// </remarks>
    public sealed partial class BatchPosePredictor : IDisposable
    {
        /// <summary>
        /// Most ticks <see cref="Advance"/> runs for one call after a pause (half a second at 50 Hz).
        /// </summary>
        public const int DefaultMaxCatchUpTicks = 25;

        readonly InferenceSession m_Session;
        readonly LstmSession[] m_Tiers;   // ascending batch sizes; the last holds Capacity rows
        readonly AvatarSlot[] m_Slots;    // by Id
        readonly AvatarSlot[] m_Active;   // by row, [0, Count)
        readonly bool[] m_RanRow;
        readonly int[] m_Free;            // free slot ids, a stack
        int m_FreeCount;
        readonly float[] m_ScratchH, m_ScratchC;
        readonly Skeleton m_ReferenceSkeleton;
        readonly Skeleton[] m_SkeletonCache;
        readonly float[] m_SkeletonSizes;
        readonly BodyProportions[] m_SkeletonProportions;
        int m_SkeletonNext;
        int m_Tier;
        AvatarSettings m_Defaults;
        TickSchedule m_Schedule;
        int m_MaxCatchUpTicks = DefaultMaxCatchUpTicks;
        bool m_Disposed;

        /// <summary>Loads a model file for up to <paramref name="capacity"/> avatars.</summary>
        /// <exception cref="ModelException">The model breaks the contract, its metadata cannot be honoured, or its
        /// graph fixes the batch size.</exception>
        public static BatchPosePredictor Load(string path, int capacity, AvatarSettings? settings = null) =>
            new BatchPosePredictor(File.ReadAllBytes(path), Path.GetFileName(path), capacity, settings);

        /// <summary>
        /// Creates a predictor for up to <paramref name="capacity"/> avatars from a model held in memory.
        /// </summary>
        /// <param name="model">The .onnx file's bytes.</param>
        /// <param name="modelName">A name for messages, e.g. the file name.</param>
        /// <param name="capacity">Most avatars at once (1 to 4096); every slot's buffers are made now.</param>
        /// <param name="settings">What each avatar starts with; <see cref="AvatarSettings.Default"/> when null.</param>
        /// <exception cref="ModelException">The model breaks the contract, its metadata cannot be honoured, or its
        /// graph fixes the batch size.</exception>
        /// <exception cref="OnnxRuntimeUnavailableException">ONNX Runtime's natives cannot be loaded here.</exception>
        public BatchPosePredictor(byte[] model, string modelName, int capacity, AvatarSettings? settings = null)
        {
            if (model == null) throw new ArgumentNullException(nameof(model));
            if (capacity < 1 || capacity > 4096)
                throw new ArgumentOutOfRangeException(nameof(capacity), capacity,
                    "capacity must be between 1 and 4096 avatars");
            var defaults = settings ?? AvatarSettings.Default;
            defaults.Validate();
            m_Defaults = defaults;
            ModelName = modelName ?? "(model)";
            Capacity = capacity;

            using (var options = OnnxRuntimeNatives.Load(() => LstmSession.CreateSessionOptions()))
            {
                try
                {
                    m_Session = new InferenceSession(model, options);
                }
                catch (OnnxRuntimeException e)
                {
                    throw new ModelException(ModelName, "ONNX Runtime cannot load it: " + e.Message, e);
                }
            }
            int tierCount = 1;
            while ((1 << (tierCount - 1)) < capacity) tierCount++;
            m_Tiers = new LstmSession[tierCount];
            try
            {
                for (int i = 0; i < tierCount; i++)
                    m_Tiers[i] = new LstmSession(m_Session, false, ModelName, Math.Min(1 << i, capacity));
                Metadata = ModelDescription.Read(m_Session, ModelName);
            }
            catch
            {
                Release();
                throw;
            }

            var widest = m_Tiers[tierCount - 1];
            m_ScratchH = new float[widest.Layers * capacity * widest.HiddenSize];
            m_ScratchC = new float[m_ScratchH.Length];
            m_ReferenceSkeleton = ReferenceSkeleton.Scale(Metadata.ReferenceSkeleton, Metadata.ReferenceBodySize);
            m_SkeletonCache = new Skeleton[2 * capacity];
            m_SkeletonSizes = new float[2 * capacity];
            m_SkeletonProportions = new BodyProportions[2 * capacity];
            m_Slots = new AvatarSlot[capacity];
            m_Active = new AvatarSlot[capacity];
            m_RanRow = new bool[capacity];
            m_Free = new int[capacity];
            for (int i = 0; i < capacity; i++)
            {
                m_Slots[i] = new AvatarSlot(this, i, Metadata, m_ReferenceSkeleton);
                m_Free[i] = capacity - 1 - i; // slot 0 is handed out first
            }
            m_FreeCount = capacity;
        }

        /// <summary>The model's name as given (its file name), for messages.</summary>
        public string ModelName { get; }

        /// <summary>The model's checked metadata.</summary>
        public ModelDescription Metadata { get; }

        /// <summary>Ticks per second the model must be stepped at.</summary>
        public double FrameRate => Metadata.FrameRate;

        /// <summary>Seconds between two model ticks.</summary>
        public double TickPeriod => 1.0 / Metadata.FrameRate;

        /// <summary>Most avatars at once.</summary>
        public int Capacity { get; }

        /// <summary>Avatars present now.</summary>
        public int Count { get; private set; }

        /// <summary>
        /// Rows the next model call runs: the smallest batch size that holds <see cref="Count"/> avatars.
        /// </summary>
        public int BatchRows => m_Tiers[m_Tier].BatchSize;

        /// <summary>
        /// The present avatar at <paramref name="index"/>, 0 to <see cref="Count"/> − 1 (the order changes when one
        /// leaves).
        /// </summary>
        public AvatarSlot this[int index]
        {
            get
            {
                if ((uint)index >= (uint)Count)
                    throw new ArgumentOutOfRangeException(nameof(index), index, $"index must be in [0, {Count})");
                return m_Active[index];
            }
        }

        /// <summary>The settings each avatar starts with when it joins.</summary>
        public AvatarSettings Defaults
        {
            get => m_Defaults;
            set
            {
                value.Validate();
                m_Defaults = value;
            }
        }

        /// <summary>Model ticks run (by <see cref="Step()"/> or <see cref="Advance"/>).</summary>
        public long Ticks { get; private set; }

        /// <summary>
        /// Ticks <see cref="Advance"/> did not run because a pause exceeded <see cref="MaxCatchUpTicks"/>.
        /// </summary>
        public long SkippedTicks { get; private set; }

        /// <summary>
        /// Most ticks run by one <see cref="Advance"/> call after a pause (default 25); older ones are skipped.
        /// </summary>
        public int MaxCatchUpTicks
        {
            get => m_MaxCatchUpTicks;
            set =>
                m_MaxCatchUpTicks = value >= 1 ? value
                : throw new ArgumentOutOfRangeException(nameof(value), value, "must be at least 1");
        }

        /// <summary>
        /// A new avatar: a free slot, from zero state, with <paramref name="calibration"/> (null: devices count as
        /// joints, the model's reference body size) and <see cref="Defaults"/>. The others are not touched.
        /// </summary>
        /// <exception cref="InvalidOperationException">All <see cref="Capacity"/> slots are taken.</exception>
        public AvatarSlot Join(BodyCalibration calibration = null)
        {
            if (!TryJoin(out var slot, calibration))
                throw new InvalidOperationException(
                    $"all {Capacity} avatar slots are taken; make the predictor with a larger capacity or let an " +
                    "avatar leave first");
            return slot;
        }

        /// <summary>As <see cref="Join"/>; false when every slot is taken.</summary>
        public bool TryJoin(out AvatarSlot slot, BodyCalibration calibration = null)
        {
            ThrowIfDisposed();
            slot = null;
            if (m_FreeCount == 0) return false;
            int needed = TierFor(Count + 1);
            if (needed != m_Tier) SwitchTier(needed, Count);
            slot = m_Slots[m_Free[--m_FreeCount]];
            int row = Count++;
            m_Active[row] = slot;
            m_Tiers[m_Tier].ResetState(row);
            slot.Activate(row, calibration, m_Defaults);
            return true;
        }

        /// <summary>
        /// The avatar leaves: its slot is freed for the next join. The last avatar takes its row (state copied
        /// exactly); no other avatar is touched.
        /// </summary>
        /// <exception cref="ArgumentException">The slot belongs to another predictor.</exception>
        /// <exception cref="InvalidOperationException">The slot has no avatar (it left already).</exception>
        public void Leave(AvatarSlot slot)
        {
            ThrowIfDisposed();
            if (slot == null) throw new ArgumentNullException(nameof(slot));
            if (!ReferenceEquals(slot.Predictor, this))
                throw new ArgumentException("the avatar slot belongs to another predictor", nameof(slot));
            if (!slot.IsActive)
                throw new InvalidOperationException($"avatar slot {slot.Id} has no avatar; it left already");
            int row = slot.Row, last = Count - 1;
            if (row != last)
            {
                MoveRow(last, row);
                m_Active[row] = m_Active[last];
                m_Active[row].Row = row;
            }
            m_Active[last] = null;
            Count--;
            slot.Deactivate();
            m_Free[m_FreeCount++] = slot.Id;
            int needed = TierFor(Count);
            if (needed != m_Tier) SwitchTier(needed, Count);
        }

        /// <summary>
        /// One model tick for every avatar, stamped <see cref="Ticks"/> × <see cref="TickPeriod"/>; see
        /// <see cref="Step(double)"/>.
        /// </summary>
        public void Step() => Step(Ticks * TickPeriod);

        /// <summary>
        /// One model tick for every avatar in one call: each avatar's input set by <see cref="AvatarSlot.SetInput"/>
        /// (or lost tracking for an avatar that has started and has none), then each avatar's output decoded into its
        /// <see cref="AvatarSlot.Prediction"/> and <see cref="AvatarSlot.Pose"/>. Avatars that have had no input yet
        /// are not decoded. Allocates nothing.
        /// </summary>
        /// <param name="tickTime">The tick's time in the clock <see cref="AvatarSlot.Evaluate(double, CanonicalPose)"/>
        /// is called with.</param>
        public void Step(double tickTime)
        {
            ThrowIfDisposed();
            Ticks++;
            var lstm = m_Tiers[m_Tier];
            bool any = false;
            for (int row = 0; row < Count; row++)
            {
                bool runs = m_Active[row].Encode(lstm.InputRow(row), out bool startsNow);
                if (startsNow) lstm.ResetState(row);
                m_RanRow[row] = runs;
                any |= runs;
            }
            if (!any) return; // nobody has input yet: no call
            lstm.Step();
            for (int row = 0; row < Count; row++)
            {
                if (m_RanRow[row] && !m_Active[row].Decode(lstm.OutputRow(row), tickTime))
                    lstm.ResetState(row); // a non-finite state would poison this avatar's later ticks
            }
        }

        /// <summary>
        /// Runs every model tick due by <paramref name="localTime"/> (ticks fall on multiples of
        /// <see cref="TickPeriod"/> in the local clock), each avatar's input played from its network buffer for that
        /// tick unless set directly. Call it every frame with the clock the samples' arrival times use. Returns how
        /// many ticks ran. After a pause longer than <see cref="MaxCatchUpTicks"/> ticks only that many run. Allocates
        /// nothing.
        /// </summary>
        public int Advance(double localTime)
        {
            ThrowIfDisposed();
            if (double.IsNaN(localTime) || double.IsInfinity(localTime))
                throw new ArgumentOutOfRangeException(nameof(localTime), localTime, "the local time must be finite");
            double period = TickPeriod;
            int due = m_Schedule.Take(localTime, period, m_MaxCatchUpTicks, out long first, out long skipped);
            SkippedTicks += skipped;
            for (int k = 0; k < due; k++)
            {
                double tickTime = (first + k) * period;
                for (int row = 0; row < Count; row++) m_Active[row].PullFromBuffer(tickTime);
                Step(tickTime);
            }
            return due;
        }

        /// <summary>
        /// Releases the bindings and tensors of every batch size, then the session. Safe to call twice.
        /// </summary>
        public void Dispose()
        {
            if (m_Disposed) return;
            m_Disposed = true;
            Release();
        }

        /// <summary>
        /// The reference skeleton scaled to a body size (and shaped to the proportions, for a model that takes them):
        /// shared by the avatars of that body, made once.
        /// </summary>
        internal Skeleton SkeletonFor(float bodySize, BodyProportions proportions)
        {
            if (!Metadata.ShapesSkeleton(proportions)) proportions = BodyProportions.Unknown;
            if (bodySize == Metadata.ReferenceBodySize && proportions.IsUnknown) return m_ReferenceSkeleton;
            for (int i = 0; i < m_SkeletonCache.Length; i++)
                if (m_SkeletonSizes[i] == bodySize && m_SkeletonProportions[i] == proportions
                    && m_SkeletonCache[i] != null)
                    return m_SkeletonCache[i];
            var skeleton = Metadata.SkeletonFor(bodySize, proportions);
            m_SkeletonCache[m_SkeletonNext] = skeleton;
            m_SkeletonSizes[m_SkeletonNext] = bodySize;
            m_SkeletonProportions[m_SkeletonNext] = proportions;
            m_SkeletonNext = (m_SkeletonNext + 1) % m_SkeletonCache.Length;
            return skeleton;
        }

        int TierFor(int avatars)
        {
            int tier = 0;
            while (tier < m_Tiers.Length - 1 && m_Tiers[tier].BatchSize < avatars) tier++;
            return tier;
        }

        // Carries rows [0, rows) of the state into the bound tensors of another batch size; the other rows start at
        // zero.
        void SwitchTier(int to, int rows)
        {
            var source = m_Tiers[m_Tier];
            var target = m_Tiers[to];
            int layers = source.Layers, hidden = source.HiddenSize, a = source.BatchSize, b = target.BatchSize;
            int length = layers * b * hidden;
            Array.Clear(m_ScratchH, 0, length);
            Array.Clear(m_ScratchC, 0, length);
            var h = source.HiddenState;
            var c = source.CellState;
            for (int layer = 0; layer < layers; layer++)
            {
                int count = Math.Min(rows, Math.Min(a, b)) * hidden;
                h.Slice(layer * a * hidden, count).CopyTo(m_ScratchH.AsSpan(layer * b * hidden));
                c.Slice(layer * a * hidden, count).CopyTo(m_ScratchC.AsSpan(layer * b * hidden));
            }
            target.SetState(m_ScratchH.AsSpan(0, length), m_ScratchC.AsSpan(0, length));
            m_Tier = to;
        }

        // Copies one row's state onto another row of the current batch size.
        void MoveRow(int from, int to)
        {
            var lstm = m_Tiers[m_Tier];
            int layers = lstm.Layers, hidden = lstm.HiddenSize, batch = lstm.BatchSize;
            int length = layers * batch * hidden;
            lstm.HiddenState.CopyTo(m_ScratchH);
            lstm.CellState.CopyTo(m_ScratchC);
            for (int layer = 0; layer < layers; layer++)
            {
                int f = (layer * batch + from) * hidden, t = (layer * batch + to) * hidden;
                Array.Copy(m_ScratchH, f, m_ScratchH, t, hidden);
                Array.Copy(m_ScratchC, f, m_ScratchC, t, hidden);
            }
            lstm.SetState(m_ScratchH.AsSpan(0, length), m_ScratchC.AsSpan(0, length));
        }

        void Release()
        {
            if (m_Tiers != null)
                foreach (var tier in m_Tiers) tier?.Dispose();
            m_Session?.Dispose();
        }

        void ThrowIfDisposed()
        {
            if (m_Disposed) throw new ObjectDisposedException(nameof(BatchPosePredictor));
        }
    }
}
