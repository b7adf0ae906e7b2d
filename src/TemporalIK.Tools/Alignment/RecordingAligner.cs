using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// Aligns a tracker recording in time with a mocap take worn at the same time, as the report did: the vertical
    /// track of each device and of its joint (Head, LeftHand, RightHand by forward kinematics), resampled to a common
    /// rate, compared by normalised cross-correlation over a window of lags; the same per chunk of the recording; then
    /// a clock model fitted robustly to the chunks' lags: one rate (drift, in ppm) and one offset per stretch between
    /// steps (a stretch the recording dropped without its times showing it), each step located between its chunks.
    /// </summary>
    /// <remarks>
    /// <para>The devices' heights are compared with their joints' heights directly, or, when the recording's header
    /// carries a calibration, with its device offsets taken off first. Heights need no common horizontal frame, so the
    /// mocap and the tracking system may be placed and turned differently on the floor; both must have +Y up.</para>
    /// <para>Each correlation is the mean of the devices' Pearson correlations at that lag, over the samples both
    /// tracks have (lost tracking and long gaps leave holes, not zeros); a device whose height hardly changes within
    /// the window is left out there. The whole window of lags is searched at <see cref="AlignmentOptions.CoarseRate"/>,
    /// the best lag refined at <see cref="AlignmentOptions.Rate"/>, and the peak placed between samples by the
    /// parabola through it and its neighbours.</para>
    /// </remarks>
    public sealed class RecordingAligner
    {
        const double k_LocateRate = 200;

        readonly AlignmentOptions m_Options;

        /// <summary>An aligner with <paramref name="options"/> (null: the defaults); throws on a bad option.</summary>
        public RecordingAligner(AlignmentOptions options = null)
        {
            m_Options = options ?? new AlignmentOptions();
            m_Options.Validate();
        }

        /// <summary>The options.</summary>
        public AlignmentOptions Options => m_Options;

        sealed class Grids
        {
            public UniformTrack[] Recording;
            public UniformTrack[] Take;

            // Per device, the second row of its rotation matrix: how a lever arm in the device's frame moves it up.
            public UniformTrack[][] Lever;
        }

        /// <summary>
        /// Aligns <paramref name="recording"/> (named <paramref name="recordingName"/> in messages) with
        /// <paramref name="take"/>. Throws an <see cref="InvalidDataException"/> naming the files when the recording is
        /// too short, the tracks do not move, they do not overlap within the window of lags, or nothing correlates.
        /// </summary>
        public AlignmentResult Align(TrackerRecording recording, MocapTake take, string recordingName = null)
        {
            if (recording == null) throw new ArgumentNullException(nameof(recording));
            if (take == null) throw new ArgumentNullException(nameof(take));
            var name = recordingName ?? "tracker recording";
            var o = m_Options;
            var frames = recording.Frames;
            if (frames.Count < 2 || recording.Duration < 1)
                throw new InvalidDataException(
                    $"{name}: {frames.Count} sample(s) over {recording.Duration:0.###} s; alignment needs at least " +
                    "1 s of samples");
            double t0 = frames[0].Time, t1 = frames[frames.Count - 1].Time;
            double s0 = take.TimeOf(0), s1 = take.TimeOf(take.FrameCount - 1);
            if (s1 - s0 < 1)
                throw new InvalidDataException(
                    $"{take.Path}: {take.FrameCount} frames ({s1 - s0:0.###} s); alignment needs at least 1 s of take");

            var calibration = recording.Header?.Calibration;
            var warnings = new List<string>();
            var fine = Build(recording, take, calibration, o.Rate);
            var coarse = Build(recording, take, calibration, o.CoarseRate);

            double centre = s0 + o.ExpectedStart - t0;
            double lo = centre - o.MaxLag, hi = centre + o.MaxLag;
            double shorter = Math.Min(t1 - t0, s1 - s0);
            var global = Search(fine, coarse, t0, t1 + 1e-9, lo, hi, 0.5 * shorter);
            if (!global.Found)
            {
                if (global.Problem == "flat")
                    throw new InvalidDataException(
                        $"{name}: the devices' heights hardly change (standard deviation under " +
                        $"{o.FlatThreshold * 1000:0.#} mm): there is nothing to correlate with {take.Path}; record " +
                        "vertical motion (crouch, raise and lower the hands) for alignment");
                throw new InvalidDataException(
                    $"{name} (samples {t0:0.###}-{t1:0.###} s) and {take.Path} (frames at {s0:0.###}-{s1:0.###} s) " +
                    $"overlap by less than half the shorter at every lag from {lo:0.###} to {hi:0.###} s; record " +
                    "both at once, or say where the recording starts on the take with --expected-start (and " +
                    "--max-lag)");
            }

            var chunks = MakeChunks(t0, t1);
            foreach (var chunk in chunks)
                chunk.Peak = Search(fine, coarse, chunk.Start, chunk.End, lo, hi, 0.5 * (chunk.End - chunk.Start));

            var model = Fit(chunks, global, (a, b) => Search(fine, coarse, a, b, lo, hi, 0.5 * (b - a)), name,
                take.Path, lo, hi, warnings, out var groups);
            var drops = new List<DroppedStretch>();
            var segments = new List<ClockSegment>();
            double rate = model.Rate;
            for (int g = 0; g < groups.Count; g++)
            {
                segments.Add(new ClockSegment
                {
                    Start = g == 0 ? t0 : segments[g - 1].End,
                    End = t1,
                    Offset = model.Offsets[g],
                });
                if (g + 1 < groups.Count)
                {
                    var before = groups[g][groups[g].Count - 1];
                    var after = groups[g + 1][0];
                    double at = Locate(fine, before, after, model.Offsets[g], model.Offsets[g + 1], rate);
                    segments[g].End = at;
                    drops.Add(new DroppedStretch
                    {
                        RecordingTime = at,
                        TakeTime = model.Offsets[g] + rate * at,
                        Seconds = model.Offsets[g + 1] - model.Offsets[g],
                    });
                }
            }
            var clock = new ClockModel(rate, segments);
            foreach (var chunk in chunks)
                if (chunk.Peak.Found)
                    chunk.Residual = chunk.Peak.Lag - (clock.ToTake(chunk.Centre) - chunk.Centre);

            // The take's frames the recording covers.
            double first = double.PositiveInfinity, lastTime = double.NegativeInfinity;
            foreach (var s in segments)
            {
                first = Math.Min(first, s.Offset + rate * s.Start);
                lastTime = Math.Max(lastTime, s.Offset + rate * s.End);
            }
            int f0 = Math.Max(0, (int)Math.Ceiling((first - s0) * take.FrameRate - 1e-6));
            int f1 = Math.Min(take.FrameCount - 1, (int)Math.Floor((lastTime - s0) * take.FrameRate + 1e-6));
            if (f1 - f0 < 1)
                throw new InvalidDataException(
                    $"{name} falls on {take.Path}'s clock at {first:0.###}-{lastTime:0.###} s, outside its frames " +
                    $"({s0:0.###}-{s1:0.###} s): they do not overlap");
            if ((f1 - f0) / take.FrameRate < 0.5 * shorter)
                warnings.Add($"the recording covers only {(f1 - f0) / take.FrameRate:0.0} s of the take");

            FitQuality(fine, clock, out var explained, out var residuals);
            return new AlignmentResult
            {
                Recording = name,
                Take = take.Path,
                Options = o,
                RecordingStart = t0,
                RecordingEnd = t1,
                TakeStart = s0,
                TakeEnd = s1,
                OffsetsApplied = calibration != null,
                Clock = clock,
                Global = global,
                Chunks = chunks,
                Drops = drops,
                Gaps = FindGaps(frames),
                FirstFrame = f0,
                LastFrame = f1,
                FitExplained = explained,
                FitResiduals = residuals,
                Warnings = warnings,
            };
        }

        // ---- tracks ------------------------------------------------------------------------------------------------

        Grids Build(TrackerRecording recording, MocapTake take, RecordedCalibration calibration, double rate)
        {
            var frames = recording.Frames;
            int n = frames.Count;
            var times = new double[n];
            for (int i = 0; i < n; i++) times[i] = frames[i].Time;
            double t0 = times[0], t1 = times[n - 1];
            int count = (int)Math.Floor((t1 - t0) * rate + 1e-9) + 1;
            var grids = new Grids
            {
                Recording = new UniformTrack[3], Take = new UniformTrack[3], Lever = new UniformTrack[3][],
            };

            int frameCount = take.FrameCount;
            var takeTimes = new double[frameCount];
            var allValid = new bool[frameCount];
            for (int f = 0; f < frameCount; f++)
            {
                takeTimes[f] = take.TimeOf(f);
                allValid[f] = true;
            }
            double s0 = takeTimes[0];
            int takeCount = (int)Math.Floor((takeTimes[frameCount - 1] - s0) * rate + 1e-9) + 1;
            // A take frame interval is always interpolated across, however long.
            double takeGap = 2 / take.FrameRate;

            for (int d = 0; d < 3; d++)
            {
                var device = (TrackerDevice)d;
                var values = new double[n];
                var valid = new bool[n];
                var lever = new[] { new double[n], new double[n], new double[n] };
                for (int i = 0; i < n; i++)
                {
                    var pose = frames[i][device];
                    if (!TrackerInputGuard.IsUsable(pose)) continue;
                    valid[i] = true;
                    values[i] = calibration != null ? calibration.Offsets[device].Remove(pose).Position.Y
                        : pose.Position.Y;
                    var q = System.Numerics.Quaternion.Normalize(pose.Rotation);
                    lever[0][i] = 2 * (q.X * q.Y + q.Z * q.W);
                    lever[1][i] = 1 - 2 * (q.X * q.X + q.Z * q.Z);
                    lever[2][i] = 2 * (q.Y * q.Z - q.X * q.W);
                }
                grids.Recording[d] = UniformTrack.Resample(times, values, valid, t0, rate, count, m_Options.MaxGap);
                grids.Lever[d] = new UniformTrack[3];
                for (int k = 0; k < 3; k++)
                    grids.Lever[d][k] = UniformTrack.Resample(times, lever[k], valid, t0, rate, count,
                        m_Options.MaxGap);

                var heights = new double[frameCount];
                for (int f = 0; f < frameCount; f++) heights[f] = take.JointPosition(device, f).Y;
                grids.Take[d] = UniformTrack.Resample(takeTimes, heights, allValid, s0, rate, takeCount,
                    Math.Max(takeGap, m_Options.MaxGap));
            }
            return grids;
        }

        List<ChunkLag> MakeChunks(double t0, double t1)
        {
            double length = m_Options.Chunk, duration = t1 - t0;
            int count = Math.Max(1, (int)Math.Floor(duration / length + 1e-9));
            if (duration - count * length >= length / 2) count++;
            var chunks = new List<ChunkLag>(count);
            for (int i = 0; i < count; i++)
                chunks.Add(new ChunkLag
                {
                    Index = i,
                    Start = t0 + i * length,
                    End = i == count - 1 ? t1 : t0 + (i + 1) * length,
                });
            return chunks;
        }

        static List<RecordingGap> FindGaps(IReadOnlyList<TrackerFrame> frames)
        {
            var gaps = new List<RecordingGap>();
            double rate = TrackerRecordingBuilder.MeasuredRate(frames);
            double limit = Math.Max(0.1, rate > 0 ? 5 / rate : 0.1);
            for (int i = 1; i < frames.Count; i++)
            {
                double gap = frames[i].Time - frames[i - 1].Time;
                if (gap > limit) gaps.Add(new RecordingGap { Start = frames[i - 1].Time, Seconds = gap });
            }
            return gaps;
        }

        // ---- correlation -------------------------------------------------------------------------------------------

        /// <summary>
        /// The peak of the combined correlation of recording times [from, to) over lags [lo, hi]: coarse over the
        /// whole window, then fine around the coarse peak.
        /// </summary>
        LagPeak Search(Grids fine, Grids coarse, double from, double to, double lo, double hi, double minSeconds)
        {
            var o = m_Options;
            var flat = o.FlatThreshold;

            // Coarse: every lag of the window.
            var xc = coarse.Recording;
            var yc = coarse.Take;
            int a = Math.Max(0, (int)Math.Ceiling((from - xc[0].Start) * o.CoarseRate - 1e-9));
            int b = Math.Min(xc[0].Count, (int)Math.Ceiling((to - xc[0].Start) * o.CoarseRate - 1e-9));
            var active = Active(xc, a, b, flat);
            if (active.All(x => !x)) return new LagPeak { Problem = "flat", DevicePeaks = Nan3() };
            double origin = yc[0].Start - xc[0].Start;
            int kLo = (int)Math.Ceiling((lo - origin) * o.CoarseRate);
            int kHi = (int)Math.Floor((hi - origin) * o.CoarseRate);
            int minCount = Math.Max(3, (int)(minSeconds * o.CoarseRate));
            var r = new double[Math.Max(0, kHi - kLo + 1)];
            int best = -1;
            for (int k = kLo; k <= kHi; k++)
            {
                r[k - kLo] = Combined(xc, yc, active, a, b, k, minCount, flat, null, out _);
                if (!double.IsNaN(r[k - kLo]) && (best < 0 || r[k - kLo] > r[best])) best = k - kLo;
            }
            if (best < 0) return new LagPeak { Problem = "no overlap", DevicePeaks = Nan3() };
            double sharpness = Sharpness(r, best);
            double coarseLag = origin + (kLo + best) / o.CoarseRate;

            // Fine: a few coarse samples either side of the coarse peak, moved along while the peak is at an edge.
            var xf = fine.Recording;
            var yf = fine.Take;
            int af = Math.Max(0, (int)Math.Ceiling((from - xf[0].Start) * o.Rate - 1e-9));
            int bf = Math.Min(xf[0].Count, (int)Math.Ceiling((to - xf[0].Start) * o.Rate - 1e-9));
            var activeFine = Active(xf, af, bf, flat);
            for (int d = 0; d < 3; d++) activeFine[d] &= active[d];
            double originFine = yf[0].Start - xf[0].Start;
            int fLo = (int)Math.Ceiling((lo - originFine) * o.Rate), fHi = (int)Math.Floor((hi - originFine) * o.Rate);
            int half = (int)Math.Ceiling(2 * o.Rate / o.CoarseRate);
            int centre = (int)Math.Round((coarseLag - originFine) * o.Rate);
            int minFine = Math.Max(3, (int)(minSeconds * o.Rate));
            var values = new Dictionary<int, double>();
            double Value(int k)
            {
                if (k < fLo || k > fHi) return double.NaN;
                if (!values.TryGetValue(k, out double v))
                {
                    v = CombinedLever(fine, activeFine, af, bf, k, minFine, flat, null, out _);
                    values[k] = v;
                }
                return v;
            }
            int kBest = centre;
            for (int pass = 0; pass < 6; pass++)
            {
                int from0 = centre - half, to0 = centre + half;
                kBest = int.MinValue;
                for (int k = from0; k <= to0; k++)
                {
                    double v = Value(k);
                    if (!double.IsNaN(v) && (kBest == int.MinValue || v > Value(kBest))) kBest = k;
                }
                if (kBest == int.MinValue) return new LagPeak { Problem = "no overlap", DevicePeaks = Nan3() };
                bool atEdge = (kBest == from0 && kBest > fLo) || (kBest == to0 && kBest < fHi);
                if (!atEdge) break;
                centre = kBest;
            }
            double peak = Value(kBest), left = Value(kBest - 1), right = Value(kBest + 1);
            double delta = 0;
            if (!double.IsNaN(left) && !double.IsNaN(right))
            {
                double curvature = left - 2 * peak + right;
                if (curvature < 0)
                {
                    delta = Math.Max(-0.5, Math.Min(0.5, 0.5 * (left - right) / curvature));
                    peak -= 0.25 * (left - right) * delta;
                }
            }
            var devicePeaks = new double[3];
            CombinedLever(fine, activeFine, af, bf, kBest, minFine, flat, devicePeaks, out int devices);
            return new LagPeak
            {
                Lag = originFine + (kBest + delta) / o.Rate,
                Peak = peak,
                Sharpness = sharpness,
                DevicePeaks = devicePeaks,
                Devices = devices,
            };
        }

        static double[] Nan3() => new[] { double.NaN, double.NaN, double.NaN };

        static bool[] Active(UniformTrack[] tracks, int a, int b, double flat)
        {
            var active = new bool[3];
            for (int d = 0; d < 3; d++) active[d] = tracks[d].Spread(a, b, out int n) >= flat && n >= 3;
            return active;
        }

        // The peak minus the best other local maximum beyond the peak's own slope (the window's ends when none).
        static double Sharpness(double[] r, int best)
        {
            int left = best, right = best;
            while (left > 0 && !double.IsNaN(r[left - 1]) && r[left - 1] <= r[left]) left--;
            while (right < r.Length - 1 && !double.IsNaN(r[right + 1]) && r[right + 1] <= r[right]) right++;
            double other = double.NegativeInfinity;
            for (int i = 0; i < r.Length; i++)
            {
                if (i >= left && i <= right) continue;
                if (!double.IsNaN(r[i])) other = Math.Max(other, r[i]);
            }
            if (double.IsNegativeInfinity(other)) other = Math.Max(r[left], r[right]);
            return r[best] - other;
        }

        /// <summary>
        /// The mean over the active devices of the Pearson correlation of recording samples [a, b) with take samples
        /// shifted by <paramref name="shift"/>; NaN when no device has enough common samples that move.
        /// </summary>
        static double Combined(UniformTrack[] x, UniformTrack[] y, bool[] active, int a, int b, int shift,
            int minCount, double flat, double[] perDevice, out int devices)
        {
            double sum = 0;
            devices = 0;
            for (int d = 0; d < 3; d++)
            {
                double r = active[d] ? Pearson(x[d], y[d], a, b, shift, minCount, flat) : double.NaN;
                if (perDevice != null) perDevice[d] = r;
                if (double.IsNaN(r)) continue;
                sum += r;
                devices++;
            }
            return devices > 0 ? sum / devices : double.NaN;
        }

        /// <summary>
        /// The mean over the active devices of <see cref="LeverFit"/> at <paramref name="shift"/>; NaN when no
        /// device has enough common samples that move.
        /// </summary>
        static double CombinedLever(Grids grids, bool[] active, int a, int b, int shift, int minCount, double flat,
            double[] perDevice, out int devices)
        {
            double sum = 0;
            devices = 0;
            for (int d = 0; d < 3; d++)
            {
                double r = active[d]
                    ? LeverFit(grids.Recording[d], grids.Lever[d], grids.Take[d], a, b, shift, minCount, flat)
                    : double.NaN;
                if (perDevice != null) perDevice[d] = r;
                if (double.IsNaN(r)) continue;
                sum += r;
                devices++;
            }
            return devices > 0 ? sum / devices : double.NaN;
        }

        /// <summary>
        /// How well the device's height explains its joint's at one shift once the lever arm between them is solved:
        /// joint height = device height + c + m · v, with m the second row of the device's rotation matrix and v the
        /// joint's place in the device's frame (least squares, lightly regularised for devices that hardly turn).
        /// Returns the fraction of the joint height's variance explained (1: perfect), NaN without enough samples.
        /// </summary>
        /// <remarks>
        /// A device sits centimetres from its joint, and that lever arm swings its height with every turn; left in,
        /// it blurs the correlation peak by tens of milliseconds.
        /// </remarks>
        static double LeverFit(UniformTrack x, UniformTrack[] m, UniformTrack y, int a, int b, int shift,
            int minCount, double flat)
        {
            int from = Math.Max(a, -shift), to = Math.Min(b, y.Count - shift);
            if (to - from < minCount) return double.NaN;
            var xv = x.Values;
            var xo = x.Valid;
            var yv = y.Values;
            var yo = y.Valid;
            var m0 = m[0].Values;
            var m1 = m[1].Values;
            var m2 = m[2].Values;
            var sums = new LeverSums();
            for (int i = from; i < to; i++)
            {
                int j = i + shift;
                if (xo[i] && yo[j]) sums.Add(xv[i], m0[i], m1[i], m2[i], yv[j]);
            }
            if (sums.Count < minCount) return double.NaN;
            return sums.Explained(flat, out _);
        }

        /// <summary>
        /// The sums of the least-squares lever arm fit: joint height y = device height x + c + m · v, unknowns c and v.
        /// </summary>
        struct LeverSums
        {
            double m_S01, m_S02, m_S03, m_S11, m_S12, m_S13, m_S22, m_S23, m_S33;
            double m_W0, m_W1, m_W2, m_W3, m_WW, m_Y, m_YY;

            public int Count { get; private set; }

            [System.Runtime.CompilerServices.MethodImpl(
                System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
            public void Add(double x, double u1, double u2, double u3, double y)
            {
                double w = y - x;
                m_S01 += u1;
                m_S02 += u2;
                m_S03 += u3;
                m_S11 += u1 * u1;
                m_S12 += u1 * u2;
                m_S13 += u1 * u3;
                m_S22 += u2 * u2;
                m_S23 += u2 * u3;
                m_S33 += u3 * u3;
                m_W0 += w;
                m_W1 += u1 * w;
                m_W2 += u2 * w;
                m_W3 += u3 * w;
                m_WW += w * w;
                m_Y += y;
                m_YY += y * y;
                Count++;
            }

            /// <summary>
            /// The fraction of the joint height's variance explained (NaN when it varies less than
            /// <paramref name="flat"/>), and the residual's root mean square.
            /// </summary>
            public double Explained(double flat, out double rms)
            {
                int n = Count;
                rms = double.NaN;
                if (n < 4) return double.NaN;
                double tss = m_YY - m_Y * m_Y / n;
                if (!(tss > flat * flat * n)) return double.NaN;
                // Lightly regularised so that a device that hardly turns keeps a short lever arm.
                double ridge = 1e-4 * n;
                var a = new double[4, 4]
                {
                    { n, m_S01, m_S02, m_S03 },
                    { m_S01, m_S11 + ridge, m_S12, m_S13 },
                    { m_S02, m_S12, m_S22 + ridge, m_S23 },
                    { m_S03, m_S13, m_S23, m_S33 + ridge },
                };
                // A singular system (a flat track) explains nothing: beta 0.
                var beta = LinearSystem.TrySolve(a, new[] { m_W0, m_W1, m_W2, m_W3 }, 0, out var x) ? x : new double[4];
                double explained = beta[0] * m_W0 + beta[1] * m_W1 + beta[2] * m_W2 + beta[3] * m_W3;
                double rss = Math.Max(0, m_WW - explained);
                rms = Math.Sqrt(rss / n);
                return 1 - rss / tss;
            }
        }

        static double Pearson(UniformTrack x, UniformTrack y, int a, int b, int shift, int minCount, double flat)
        {
            int from = Math.Max(a, -shift), to = Math.Min(b, y.Count - shift);
            if (to - from < minCount) return double.NaN;
            var xv = x.Values;
            var xo = x.Valid;
            var yv = y.Values;
            var yo = y.Valid;
            double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
            int n = 0;
            for (int i = from; i < to; i++)
            {
                int j = i + shift;
                if (!xo[i] || !yo[j]) continue;
                double u = xv[i], v = yv[j];
                sx += u;
                sy += v;
                sxx += u * u;
                syy += v * v;
                sxy += u * v;
                n++;
            }
            if (n < minCount) return double.NaN;
            double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
            if (!(vy > flat * flat * n) || !(vx > 0)) return double.NaN;
            return (sxy - sx * sy / n) / Math.Sqrt(vx * vy);
        }

        // ---- clock model -------------------------------------------------------------------------------------------

        sealed class LineFit
        {
            public double Rate;
            public double[] Offsets;
        }

        LineFit Fit(List<ChunkLag> chunks, LagPeak global, Func<double, double, LagPeak> search, string name,
            string take, double lo, double hi, List<string> warnings, out List<List<ChunkLag>> groups)
        {
            var o = m_Options;
            bool Usable(ChunkLag c)
            {
                if (!c.Peak.Found) c.Note = c.Peak.Problem;
                else if (c.Peak.Peak < o.MinPeak) c.Note = $"peak {c.Peak.Peak:0.00} under {o.MinPeak:0.00}";
                else if (c.Peak.Sharpness < o.MinSharpness)
                    c.Note = $"sharpness {c.Peak.Sharpness:0.000} under {o.MinSharpness:0.000}";
                else return true;
                return false;
            }
            var usable = chunks.Where(Usable).ToList();
            if (usable.Count == 0)
            {
                if (!(global.Peak >= o.MinPeak))
                    throw new InvalidDataException(
                        $"{name} does not correlate with {take}: the best combined correlation of the vertical " +
                        $"tracks is {global.Peak:0.00} (at a lag of {global.Lag:0.###} s), under {o.MinPeak:0.00}, " +
                        $"and no chunk peaks clearly, searching lags from {lo:0.###} to {hi:0.###} s; are they " +
                        "recordings of the same motion, made at the same time? (If the recording started well after " +
                        "the take, say where with --expected-start; --max-lag widens the search)");
                warnings.Add("no chunk peaked clearly: one offset from the whole recording, drift not measured");
                groups = new List<List<ChunkLag>> { new List<ChunkLag>() };
                return new LineFit { Rate = 1, Offsets = new[] { global.Lag } };
            }

            // Steps: neighbours whose lags differ by more than the drift explains. A chunk next to a step may hold
            // it, and then its lag is neither side's: such chunks are halved (down to a quarter chunk) while their
            // halves disagree. A stretch of one piece that is not one lag throughout, or that leaves the stretches
            // either side of it in agreement, is an outlier (or holds the step), not a stretch of its own.
            var homogeneous = new HashSet<ChunkLag>();
            var tried = new HashSet<ChunkLag>();
            double shortest = o.Chunk / 4 - 1e-9;
            while (true)
            {
                groups = Split(usable);
                bool halved = false;
                for (int g = 0; g + 1 < groups.Count && !halved; g++)
                {
                    foreach (var c in new[] { groups[g][groups[g].Count - 1], groups[g + 1][0] })
                    {
                        if (homogeneous.Contains(c) || tried.Contains(c) || (c.End - c.Start) / 2 < shortest) continue;
                        tried.Add(c);
                        double middle = 0.5 * (c.Start + c.End);
                        var a = new ChunkLag { Start = c.Start, End = middle, Peak = search(c.Start, middle) };
                        var b = new ChunkLag { Start = middle, End = c.End, Peak = search(middle, c.End) };
                        bool bothUsable = Usable(a) & Usable(b);
                        if (bothUsable && Math.Abs(a.Peak.Lag - b.Peak.Lag) > o.StepThreshold)
                        {
                            int i = chunks.IndexOf(c);
                            chunks.RemoveAt(i);
                            chunks.InsertRange(i, new[] { a, b });
                            int u = usable.IndexOf(c);
                            usable.RemoveAt(u);
                            usable.InsertRange(u, new[] { a, b });
                            halved = true;
                            break;
                        }
                        if (bothUsable) homogeneous.Add(c);
                    }
                }
                if (halved) continue;
                ChunkLag outlier = null;
                for (int g = 0; g < groups.Count && outlier == null && groups.Count > 1; g++)
                {
                    if (groups[g].Count != 1) continue;
                    var c = groups[g][0];
                    bool excursion = g > 0 && g + 1 < groups.Count &&
                                     !IsStep(groups[g - 1][groups[g - 1].Count - 1], groups[g + 1][0], usable);
                    if (!homogeneous.Contains(c) || excursion) outlier = c;
                }
                if (outlier == null) break;
                outlier.Note = "outlier: its lag is off its neighbours' and no other piece confirms it (or it " +
                               "holds the step)";
                usable.Remove(outlier);
            }
            for (int i = 0; i < chunks.Count; i++) chunks[i].Index = i;

            LineFit fit = null;
            for (int pass = 0; pass < 4; pass++)
            {
                fit = Solve(groups);
                var residuals = new List<double>();
                for (int g = 0; g < groups.Count; g++)
                    foreach (var c in groups[g])
                        residuals.Add(Math.Abs(c.Peak.Lag - (fit.Offsets[g] + (fit.Rate - 1) * c.Centre)));
                var sorted = residuals.OrderBy(x => x).ToList();
                double sigma = 1.4826 * sorted[sorted.Count / 2];
                double limit = Math.Max(4 * sigma, 0.001);
                bool dropped = false;
                for (int g = 0; g < groups.Count; g++)
                {
                    for (int i = groups[g].Count - 1; i >= 0 && groups[g].Count > 1; i--)
                    {
                        var c = groups[g][i];
                        double res = c.Peak.Lag - (fit.Offsets[g] + (fit.Rate - 1) * c.Centre);
                        if (Math.Abs(res) <= limit) continue;
                        c.Note = $"outlier: {res * 1000:0.0} ms off the clock model";
                        groups[g].RemoveAt(i);
                        dropped = true;
                    }
                }
                if (!dropped) break;
            }
            for (int g = 0; g < groups.Count; g++)
                foreach (var c in groups[g])
                {
                    c.Used = true;
                    c.Segment = g;
                }
            if (groups.All(g => g.Count < 2))
                warnings.Add("no two confident chunks in one stretch: the drift is not measured (taken as 0 ppm)");
            int left = chunks.Count(c => !c.Used);
            if (left > 0)
                warnings.Add($"{left} of {chunks.Count} chunks left out of the clock model (see their notes)");
            return fit;
        }

        // The drift between neighbours, as the median of their slopes that a clock could have (under 1000 ppm).
        static double Drift(List<ChunkLag> usable)
        {
            var slopes = new List<double>();
            for (int i = 1; i < usable.Count; i++)
                slopes.Add((usable[i].Peak.Lag - usable[i - 1].Peak.Lag) / (usable[i].Centre - usable[i - 1].Centre));
            var plausible = slopes.Where(x => Math.Abs(x) < 1e-3).ToList();
            var chosen = plausible.Count > 0 ? plausible : slopes;
            chosen.Sort();
            return chosen.Count > 0 ? chosen[chosen.Count / 2] : 0;
        }

        bool IsStep(ChunkLag a, ChunkLag b, List<ChunkLag> usable) =>
            Math.Abs(b.Peak.Lag - a.Peak.Lag - Drift(usable) * (b.Centre - a.Centre)) > m_Options.StepThreshold;

        List<List<ChunkLag>> Split(List<ChunkLag> usable)
        {
            var groups = new List<List<ChunkLag>> { new List<ChunkLag> { usable[0] } };
            for (int i = 1; i < usable.Count; i++)
            {
                if (IsStep(usable[i - 1], usable[i], usable)) groups.Add(new List<ChunkLag>());
                groups[groups.Count - 1].Add(usable[i]);
            }
            return groups;
        }

        // Least squares: one slope for all groups, one intercept per group (lag = intercept + slope * time).
        static LineFit Solve(List<List<ChunkLag>> groups)
        {
            double num = 0, den = 0;
            var means = new (double T, double L)[groups.Count];
            for (int g = 0; g < groups.Count; g++)
            {
                double mt = groups[g].Average(c => c.Centre), ml = groups[g].Average(c => c.Peak.Lag);
                means[g] = (mt, ml);
                foreach (var c in groups[g])
                {
                    num += (c.Centre - mt) * (c.Peak.Lag - ml);
                    den += (c.Centre - mt) * (c.Centre - mt);
                }
            }
            double slope = den > 1e-9 ? num / den : 0;
            var offsets = new double[groups.Count];
            for (int g = 0; g < groups.Count; g++) offsets[g] = means[g].L - slope * means[g].T;
            return new LineFit { Rate = 1 + slope, Offsets = offsets };
        }

        /// <summary>
        /// Where between chunk <paramref name="a"/> (on the line of offset <paramref name="offsetA"/>) and chunk
        /// <paramref name="b"/> (offset <paramref name="offsetB"/>) the recording switches lines: the time that
        /// splits the stretch from a's start to b's end so that the heights before it match the take on a's line and
        /// those after it on b's, least squares.
        /// </summary>
        double Locate(Grids fine, ChunkLag a, ChunkLag b, double offsetA, double offsetB, double rate)
        {
            double from = a.Start, to = b.End;
            int n = Math.Max(2, (int)Math.Floor((to - from) * k_LocateRate) + 1);
            var costA = new double[n];
            var costB = new double[n];
            for (int d = 0; d < 3; d++)
            {
                var x = fine.Recording[d];
                var y = fine.Take[d];
                int ia = (int)Math.Ceiling((from - x.Start) * x.Rate), ib = (int)Math.Ceiling((to - x.Start) * x.Rate);
                if (x.Spread(ia, ib, out _) < m_Options.FlatThreshold) continue;
                var eA = new double[n];
                var eB = new double[n];
                var ok = new bool[n];
                for (int i = 0; i < n; i++)
                {
                    double t = from + i / k_LocateRate;
                    double v = 0, ya = 0, yb = 0;
                    ok[i] = x.TryAt(t, out v) && y.TryAt(offsetA + rate * t, out ya) &&
                            y.TryAt(offsetB + rate * t, out yb);
                    if (!ok[i]) continue;
                    eA[i] = v - ya;
                    eB[i] = v - yb;
                }
                // Device and joint heights differ by a near constant: take each line's own, where it surely holds.
                double cA = Median(eA, ok, from, a.Start, a.End), cB = Median(eB, ok, from, b.Start, b.End);
                for (int i = 0; i < n; i++)
                {
                    if (!ok[i]) continue;
                    costA[i] += (eA[i] - cA) * (eA[i] - cA);
                    costB[i] += (eB[i] - cB) * (eB[i] - cB);
                }
            }
            // cost(i) = sum of a's errors before i + b's from i on.
            var after = new double[n + 1];
            for (int i = n - 1; i >= 0; i--) after[i] = after[i + 1] + costB[i];
            double before = 0, best = double.PositiveInfinity;
            int at = 0;
            for (int i = 0; i <= n; i++)
            {
                double cost = before + after[i];
                if (cost < best)
                {
                    best = cost;
                    at = i;
                }
                if (i < n) before += costA[i];
            }
            return Math.Min(to, from + at / k_LocateRate);
        }

        static double Median(double[] values, bool[] ok, double from, double start, double end)
        {
            var list = new List<double>();
            for (int i = 0; i < values.Length; i++)
            {
                double t = from + i / k_LocateRate;
                if (ok[i] && t >= start && t < end) list.Add(values[i]);
            }
            if (list.Count == 0) return 0;
            list.Sort();
            return list[list.Count / 2];
        }

        void FitQuality(Grids fine, ClockModel clock, out double[] explained, out double[] residuals)
        {
            explained = new double[3];
            residuals = new double[3];
            for (int d = 0; d < 3; d++)
            {
                var x = fine.Recording[d];
                var m = fine.Lever[d];
                var y = fine.Take[d];
                var sums = new LeverSums();
                for (int i = 0; i < x.Count; i += 5)
                {
                    if (!x.Valid[i] || !y.TryAt(clock.ToTake(x.TimeOf(i)), out double v)) continue;
                    sums.Add(x.Values[i], m[0].Values[i], m[1].Values[i], m[2].Values[i], v);
                }
                explained[d] = sums.Explained(m_Options.FlatThreshold, out double rms);
                residuals[d] = double.IsNaN(explained[d]) ? double.NaN : rms;
            }
        }
    }
}
