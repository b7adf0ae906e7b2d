using System.Collections.Generic;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>What <see cref="RecordingAligner.Align"/> found: the clock model, each chunk's lag, steps and
    /// gaps.</summary>
    public sealed class AlignmentResult
    {
        static readonly string[] s_Devices = { "head", "leftHand", "rightHand" };

        /// <summary>The recording aligned (its path or name).</summary>
        public string Recording { get; set; }

        /// <summary>The take it was aligned to (its path).</summary>
        public string Take { get; set; }

        /// <summary>The options used.</summary>
        public AlignmentOptions Options { get; set; }

        /// <summary>Time of the recording's first sample, seconds (its clock).</summary>
        public double RecordingStart { get; set; }

        /// <summary>Time of the recording's last sample, seconds (its clock).</summary>
        public double RecordingEnd { get; set; }

        /// <summary>Take time of the take's first canonical frame, seconds.</summary>
        public double TakeStart { get; set; }

        /// <summary>Take time of the take's last canonical frame, seconds.</summary>
        public double TakeEnd { get; set; }

        /// <summary>
        /// Whether the recording header's device offsets were taken off the devices before correlating (otherwise
        /// device heights were compared with joint heights directly).
        /// </summary>
        public bool OffsetsApplied { get; set; }

        /// <summary>The recording's clock on the take's.</summary>
        public ClockModel Clock { get; set; }

        /// <summary>
        /// Take time minus recording time at the recording's first sample, seconds: where the recording starts on
        /// the take's clock, less its own first time.
        /// </summary>
        public double Offset => Clock.ToTake(RecordingStart) - RecordingStart;

        /// <summary>The lag of the whole recording in one piece (before chunks; blends drift and drops).</summary>
        public LagPeak Global { get; set; }

        /// <summary>The chunks in recording order.</summary>
        public IReadOnlyList<ChunkLag> Chunks { get; set; }

        /// <summary>Steps between clock segments: stretches dropped (or repeated) that the times do not show.</summary>
        public IReadOnlyList<DroppedStretch> Drops { get; set; }

        /// <summary>Stretches without samples that the times do show.</summary>
        public IReadOnlyList<RecordingGap> Gaps { get; set; }

        /// <summary>First canonical frame of the take the recording covers.</summary>
        public int FirstFrame { get; set; }

        /// <summary>Last canonical frame of the take the recording covers.</summary>
        public int LastFrame { get; set; }

        /// <summary>
        /// Per device (head, left, right), over the whole recording once aligned by the clock model: the fraction of
        /// its joint height's variance that the device's height explains, with its lever arm solved (1: all; NaN:
        /// too little motion).
        /// </summary>
        public IReadOnlyList<double> FitExplained { get; set; }

        /// <summary>
        /// Per device, the root mean square of what is left of the joint's height after that fit, metres (NaN: too
        /// little motion).
        /// </summary>
        public IReadOnlyList<double> FitResiduals { get; set; }

        /// <summary>What the user should know (chunks left out, no drift measurable, ...).</summary>
        public IReadOnlyList<string> Warnings { get; set; }

        /// <summary>Everything as JSON (what <c>temporalik align --json</c> prints and alignment.json holds).</summary>
        public JsonValue ToJson()
        {
            var chunks = JsonValue.NewArray();
            foreach (var c in Chunks)
            {
                var chunk = JsonValue.NewObject()
                    .Set("index", c.Index)
                    .Set("start", Round(c.Start, 6))
                    .Set("end", Round(c.End, 6))
                    .Set("used", c.Used)
                    .Set("segment", c.Segment);
                if (c.Peak.Found)
                {
                    chunk.Set("lag", Round(c.Peak.Lag, 7))
                        .Set("peak", Round(c.Peak.Peak, 4))
                        .Set("sharpness", Round(c.Peak.Sharpness, 4))
                        .Set("devices", c.Peak.Devices)
                        .Set("devicePeaks", Peaks(c.Peak.DevicePeaks));
                    if (!double.IsNaN(c.Residual)) chunk.Set("residual", Round(c.Residual, 7));
                }
                else chunk.Set("problem", c.Peak.Problem);
                if (c.Note != null) chunk.Set("note", c.Note);
                chunks.Add(chunk);
            }
            var segments = JsonValue.NewArray();
            foreach (var s in Clock.Segments)
                segments.Add(JsonValue.NewObject().Set("start", Round(s.Start, 6)).Set("end", Round(s.End, 6))
                    .Set("offset", Round(s.Offset, 7)));
            var drops = JsonValue.NewArray();
            foreach (var d in Drops)
                drops.Add(JsonValue.NewObject().Set("recordingTime", Round(d.RecordingTime, 4))
                    .Set("takeTime", Round(d.TakeTime, 4)).Set("seconds", Round(d.Seconds, 6)));
            var gaps = JsonValue.NewArray();
            foreach (var g in Gaps)
                gaps.Add(JsonValue.NewObject().Set("start", Round(g.Start, 6)).Set("seconds", Round(g.Seconds, 6)));
            var fit = JsonValue.NewObject();
            for (int d = 0; d < 3; d++)
            {
                var device = JsonValue.NewObject();
                if (!double.IsNaN(FitExplained[d])) device.Set("explained", Round(FitExplained[d], 5));
                if (!double.IsNaN(FitResiduals[d])) device.Set("residualMm", Round(FitResiduals[d] * 1000, 2));
                fit.Set(s_Devices[d], device);
            }
            var global = JsonValue.NewObject();
            if (Global.Found)
                global.Set("lag", Round(Global.Lag, 7)).Set("peak", Round(Global.Peak, 4))
                    .Set("sharpness", Round(Global.Sharpness, 4));
            else global.Set("problem", Global.Problem);
            return JsonValue.NewObject()
                .Set("recording", Recording)
                .Set("take", Take)
                .Set("offset", Round(Offset, 7))
                .Set("recordingClockPpm", Round(Clock.RecordingClockPpm, 2))
                .Set("rate", Clock.Rate)
                .Set("offsetsApplied", OffsetsApplied)
                .Set("recordingSeconds",
                    JsonValue.FromDoubles(new[] { Round(RecordingStart, 6), Round(RecordingEnd, 6) }))
                .Set("takeSeconds", JsonValue.FromDoubles(new[] { Round(TakeStart, 6), Round(TakeEnd, 6) }))
                .Set("frames", JsonValue.FromInts(new[] { FirstFrame, LastFrame }))
                .Set("global", global)
                .Set("segments", segments)
                .Set("drops", drops)
                .Set("gaps", gaps)
                .Set("fit", fit)
                .Set("chunks", chunks)
                .Set("options", JsonValue.NewObject()
                    .Set("rate", Options.Rate).Set("coarseRate", Options.CoarseRate).Set("maxLag", Options.MaxLag)
                    .Set("expectedStart", Options.ExpectedStart).Set("chunk", Options.Chunk)
                    .Set("minPeak", Options.MinPeak).Set("minSharpness", Options.MinSharpness)
                    .Set("stepThreshold", Options.StepThreshold))
                .Set("warnings", JsonValue.FromStrings(Warnings));
        }

        static double Round(double value, int digits) => System.Math.Round(value, digits);

        static JsonValue Peaks(IReadOnlyList<double> peaks)
        {
            var array = JsonValue.NewArray();
            foreach (var p in peaks) array.Add(double.IsNaN(p) ? JsonValue.Null() : JsonValue.From(Round(p, 4)));
            return array;
        }
    }
}
