using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text;

namespace TemporalIK.Core.Tracking
{
    /// <summary>
    /// Timed samples of the three devices in runtime space, and their CSV file format (DESIGN.md):
    /// a header <c>time,head_px,head_py,head_pz,head_qx,head_qy,head_qz,head_qw,left_px,...,right_qw</c>
    /// optionally followed by <c>head_tracked,left_tracked,right_tracked</c> (0 or 1), then one row per sample:
    /// time in seconds, then position (metres) and rotation quaternion (x, y, z, w) of head, left and right.
    /// Samples need not be evenly spaced; consumers resample. An optional header block above the columns
    /// (<see cref="TrackerRecordingHeader"/>: lines starting with <c>#</c>) carries the take label, the rates, the
    /// device names and the calibration; files without one read as before.
    /// </summary>
    /// <remarks>
    /// Reading rules: fields are invariant-culture numbers; blank lines are skipped. <c>NaN</c> (also
    /// <c>nan</c>, <c>inf</c>, <c>Infinity</c>) is legal in pose fields: it is what lost tracking looks like.
    /// Without tracked columns a device counts as tracked when its seven values are finite; with them, when its flag
    /// is 1 and its values are finite with a non-zero quaternion (a flag of 1 on NaN still reads as lost). Times must
    /// be finite and increasing: a time earlier than the previous row's is an error; a row with exactly the previous
    /// row's time replaces that row (devices and runtimes repeat a sample; the later one wins) and is counted in
    /// <see cref="DuplicateTimesReplaced"/>. Finite rotations are normalised (files round them). Any other problem — a
    /// non-number, a wrong number of fields, a wrong header — is a <see cref="TrackerRecordingException"/> naming the
    /// file, line and column.
    /// </remarks>
    public sealed class TrackerRecording
    {
        static readonly string[] s_DevicePrefixes = { "head", "left", "right" };
        static readonly string[] s_PoseSuffixes = { "px", "py", "pz", "qx", "qy", "qz", "qw" };

        /// <summary>The 21 pose columns after <c>time</c> that every recording has, in order.</summary>
        public static readonly IReadOnlyList<string> PoseColumns = BuildPoseColumns();

        /// <summary>The optional tracked-flag columns, after the pose columns.</summary>
        public static readonly IReadOnlyList<string> TrackedColumns = new[]
        {
            "head_tracked", "left_tracked", "right_tracked",
        };

        /// <summary>An empty recording.</summary>
        public TrackerRecording()
        {
            Frames = new List<TrackerFrame>();
        }

        /// <summary>A recording holding a copy of <paramref name="frames"/> (in time order).</summary>
        public TrackerRecording(IEnumerable<TrackerFrame> frames)
        {
            Frames = new List<TrackerFrame>(frames);
        }

        /// <summary>The samples in time order.</summary>
        public List<TrackerFrame> Frames { get; }

        /// <summary>Number of samples.</summary>
        public int Count => Frames.Count;

        /// <summary>Time from the first to the last sample.</summary>
        public double Duration => Frames.Count < 2 ? 0 : Frames[Frames.Count - 1].Time - Frames[0].Time;

        /// <summary>The header block of the file (take, rates, devices, calibration), or null when it has
        /// none.</summary>
        public TrackerRecordingHeader Header { get; set; }

        /// <summary>How many rows the reader dropped because the next row had the same time (see remarks).</summary>
        public int DuplicateTimesReplaced { get; private set; }

        /// <summary>Reads a CSV recording; errors name the file.</summary>
        public static TrackerRecording Read(string path)
        {
            using var reader = new StreamReader(path, Encoding.UTF8);
            return Read(reader, path);
        }

        /// <summary>Parses CSV text; <paramref name="source"/> names it in errors.</summary>
        public static TrackerRecording Parse(string text, string source = null)
        {
            using var reader = new StringReader(text);
            return Read(reader, source);
        }

        /// <summary>Reads CSV from a reader; <paramref name="source"/> names it in errors.</summary>
        public static TrackerRecording Read(TextReader reader, string source = null)
        {
            var recording = new TrackerRecording();
            int lineNumber = 0;
            string line;
            bool hasFlags = false;
            bool headerSeen = false;
            var fields = new List<Field>(25);
            List<KeyValuePair<int, string>> block = null;
            while ((line = reader.ReadLine()) != null)
            {
                lineNumber++;
                if (line.Trim().Length == 0) continue;
                if (!headerSeen && line[0] == '#')
                {
                    (block ??= new List<KeyValuePair<int, string>>()).Add(new KeyValuePair<int, string>(lineNumber,
                        line));
                    continue;
                }
                Split(line, fields);
                if (!headerSeen)
                {
                    if (block != null) recording.Header = TrackerRecordingHeader.ParseBlock(block, source);
                    hasFlags = ReadHeader(line, fields, source, lineNumber);
                    headerSeen = true;
                    continue;
                }
                int expected = PoseColumns.Count + 1 + (hasFlags ? 3 : 0);
                if (fields.Count != expected)
                    throw new TrackerRecordingException(
                        $"expected {expected} comma-separated fields as in the header, found {fields.Count}", source,
                        lineNumber);

                var frame = new TrackerFrame { Time = ReadNumber(line, fields[0], "time", source, lineNumber, 1) };
                if (double.IsNaN(frame.Time) || double.IsInfinity(frame.Time))
                    throw new TrackerRecordingException("expected a finite time in seconds", source, lineNumber, 1);
                for (int d = 0; d < 3; d++)
                {
                    Span<float> v = stackalloc float[7];
                    for (int k = 0; k < 7; k++)
                    {
                        int column = 2 + d * 7 + k;
                        double value = ReadNumber(line, fields[column - 1], PoseColumns[d * 7 + k], source, lineNumber,
                            column);
                        if (!double.IsInfinity(value) && float.IsInfinity((float)value))
                            throw new TrackerRecordingException(
                                $"{PoseColumns[d * 7 + k]}: {value.ToString("R", CultureInfo.InvariantCulture)} is " +
                                "out of the float range", source, lineNumber, column);
                        v[k] = (float)value;
                    }
                    bool finite = true;
                    for (int k = 0; k < 7; k++) finite &= IsFinite(v[k]);
                    var rotation = new Quaternion(v[3], v[4], v[5], v[6]);
                    float length = rotation.Length();
                    if (finite && length > 1e-6f) rotation = Quaternion.Normalize(rotation);
                    bool usable = finite && length > 1e-6f;
                    bool tracked = usable;
                    if (hasFlags)
                    {
                        int column = PoseColumns.Count + 2 + d;
                        var text = fields[column - 1].Text(line);
                        if (text == "1") tracked = usable; // a flag cannot make NaN or a zero quaternion a pose
                        else if (text == "0") tracked = false;
                        else throw new TrackerRecordingException(
                            $"{TrackedColumns[d]}: expected 0 or 1, found '{text}'", source, lineNumber, column);
                    }
                    frame[(TrackerDevice)d] = new TrackerPose(new Vector3(v[0], v[1], v[2]), rotation, tracked);
                }

                int count = recording.Frames.Count;
                if (count > 0)
                {
                    double previous = recording.Frames[count - 1].Time;
                    if (frame.Time < previous)
                        throw new TrackerRecordingException(
                            $"time {frame.Time.ToString("R", CultureInfo.InvariantCulture)} s goes backwards from " +
                            $"the previous row's {previous.ToString("R", CultureInfo.InvariantCulture)} s; samples " +
                                "must be in time order",
                            source, lineNumber, 1);
                    if (frame.Time == previous)
                    {
                        recording.Frames[count - 1] = frame;
                        recording.DuplicateTimesReplaced++;
                        continue;
                    }
                }
                recording.Frames.Add(frame);
            }
            if (!headerSeen)
                throw new TrackerRecordingException(
                    $"expected the header line '{string.Join(",", HeaderColumns(false))}', found " +
                    (block != null ? "only the '#' header block" : "an empty file"), source, Math.Max(1, lineNumber));
            return recording;
        }

        /// <summary>
        /// Writes the CSV file (with tracked columns unless <paramref name="trackedFlags"/> is false).
        /// </summary>
        public void Write(string path, bool trackedFlags = true)
        {
            using var writer = new StreamWriter(path, false, new UTF8Encoding(false));
            Write(writer, trackedFlags);
        }

        /// <summary>
        /// Writes CSV text: the <see cref="Header"/> block when there is one, then the columns; shortest round-trip
        /// numbers, '\n' line ends. The one writer of recordings: the Unity recorder and the CLI both end here.
        /// </summary>
        public void Write(TextWriter writer, bool trackedFlags = true)
        {
            Header?.Write(writer);
            writer.Write(string.Join(",", HeaderColumns(trackedFlags)));
            writer.Write('\n');
            var sb = new StringBuilder(256);
            var inv = CultureInfo.InvariantCulture;
            foreach (var frame in Frames)
            {
                sb.Clear();
                sb.Append(frame.Time.ToString("R", inv));
                for (int d = 0; d < 3; d++)
                {
                    var pose = frame[(TrackerDevice)d];
                    Append(sb, pose.Position.X);
                    Append(sb, pose.Position.Y);
                    Append(sb, pose.Position.Z);
                    Append(sb, pose.Rotation.X);
                    Append(sb, pose.Rotation.Y);
                    Append(sb, pose.Rotation.Z);
                    Append(sb, pose.Rotation.W);
                }
                if (trackedFlags)
                    for (int d = 0; d < 3; d++)
                        sb.Append(frame[(TrackerDevice)d].IsTracked ? ",1" : ",0");
                sb.Append('\n');
                writer.Write(sb.ToString());
            }
        }

        /// <summary>The header columns of a file, with or without the tracked flags.</summary>
        public static IReadOnlyList<string> HeaderColumns(bool trackedFlags)
        {
            var columns = new List<string> { "time" };
            columns.AddRange(PoseColumns);
            if (trackedFlags) columns.AddRange(TrackedColumns);
            return columns;
        }

        static void Append(StringBuilder sb, float value)
        {
            sb.Append(',');
            sb.Append(value.ToString("R", CultureInfo.InvariantCulture));
        }

        static bool ReadHeader(string line, List<Field> fields, string source, int lineNumber)
        {
            int count = fields.Count;
            var names = HeaderColumns(true);
            if (count != names.Count && count != names.Count - 3)
                throw new TrackerRecordingException(
                    $"expected a header of {names.Count - 3} columns (time, then px,py,pz,qx,qy,qz,qw of head, left " +
                    $"and right) or {names.Count} with head_tracked,left_tracked,right_tracked; found {count} columns",
                    source, lineNumber);
            for (int i = 0; i < count; i++)
            {
                var name = fields[i].Text(line);
                if (!string.Equals(name, names[i], StringComparison.OrdinalIgnoreCase))
                    throw new TrackerRecordingException($"expected column '{names[i]}', found '{name}'", source,
                        lineNumber, i + 1);
            }
            return count == names.Count;
        }

        static void Split(string line, List<Field> fields)
        {
            fields.Clear();
            int start = 0;
            for (int i = 0; i <= line.Length; i++)
            {
                if (i == line.Length || line[i] == ',')
                {
                    fields.Add(new Field(start, i - start));
                    start = i + 1;
                }
            }
        }

        static double ReadNumber(string line, Field field, string column, string source, int lineNumber,
            int columnNumber)
        {
            var span = line.AsSpan(field.Start, field.Length).Trim();
            if (double.TryParse(span, NumberStyles.Float, CultureInfo.InvariantCulture, out double value)) return value;
            if (IsWord(span, "nan") || IsWord(span, "+nan") || IsWord(span, "-nan")) return double.NaN;
            if (IsWord(span, "inf") || IsWord(span, "+inf") || IsWord(span, "infinity") || IsWord(span, "+infinity"))
                return double.PositiveInfinity;
            if (IsWord(span, "-inf") || IsWord(span, "-infinity")) return double.NegativeInfinity;
            var text = span.ToString();
            throw new TrackerRecordingException(
                text.Length == 0 ? $"{column}: expected a number, found an empty field"
                : $"{column}: expected a number, found '{text}'",
                source, lineNumber, columnNumber);
        }

        static bool IsWord(ReadOnlySpan<char> span, string word) =>
            span.Equals(word.AsSpan(), StringComparison.OrdinalIgnoreCase);

        static bool IsFinite(float v) => !float.IsNaN(v) && !float.IsInfinity(v);

        static string[] BuildPoseColumns()
        {
            var columns = new string[21];
            for (int d = 0; d < 3; d++)
                for (int k = 0; k < 7; k++)
                    columns[d * 7 + k] = s_DevicePrefixes[d] + "_" + s_PoseSuffixes[k];
            return columns;
        }

        readonly struct Field
        {
            public readonly int Start;
            public readonly int Length;

            public Field(int start, int length)
            {
                Start = start;
                Length = length;
            }

            public string Text(string line) => line.Substring(Start, Length).Trim();
        }
    }
}
