using System;
using System.IO;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Tools.Datasets
{
    /// <summary>
    /// An aligned (recording, take) pair for training on real devices: the tracker recording <c>temporalik align</c>
    /// wrote (one sample per take frame, from time 0) and the take cut to it. Given as <c>REC.csv=TAKE.bvh</c>, or as
    /// the folder <c>align</c> wrote (its alignment.json names both files).
    /// </summary>
    public sealed class RecordingPair
    {
        /// <summary>A pair of the two files.</summary>
        public RecordingPair(string recording, string take)
        {
            Recording = recording ?? throw new ArgumentNullException(nameof(recording));
            Take = take ?? throw new ArgumentNullException(nameof(take));
        }

        /// <summary>The aligned tracker recording (CSV).</summary>
        public string Recording { get; }

        /// <summary>The take cut to the recording (BVH).</summary>
        public string Take { get; }

        /// <summary>
        /// <c>REC.csv=TAKE.bvh</c> (split at the last '='), or a folder <c>temporalik align</c> wrote; throws naming
        /// what was expected.
        /// </summary>
        public static RecordingPair Parse(string text)
        {
            if (string.IsNullOrWhiteSpace(text))
                throw new ArgumentException("--pair expects RECORDING.csv=TAKE.bvh or a folder 'align' wrote");
            if (Directory.Exists(text))
            {
                var description = Path.Combine(text, "alignment.json");
                if (!File.Exists(description))
                    throw new ArgumentException(
                        $"--pair {text}: the folder holds no alignment.json; expected a folder 'temporalik align' " +
                        "wrote, or RECORDING.csv=TAKE.bvh");
                var json = JsonValue.ReadFile(description);
                if (!json.TryGet("outputs", out var outputs) || !outputs.TryGet("recording", out var recording) ||
                    !outputs.TryGet("take", out var take))
                    throw json.Error("expected \"outputs\": { \"recording\", \"take\" } as 'temporalik align' writes");
                return new RecordingPair(Path.Combine(text, recording.AsString()), Path.Combine(text, take.AsString()));
            }
            int eq = text.LastIndexOf('=');
            if (eq <= 0 || eq == text.Length - 1)
                throw new ArgumentException(
                    $"--pair expects RECORDING.csv=TAKE.bvh or a folder 'align' wrote, found '{text}'");
            return new RecordingPair(text.Substring(0, eq), text.Substring(eq + 1));
        }

        /// <summary>
        /// The pair's name in a data set: the take's folder, then the two file names joined by '='
        /// (<c>aligned/rec.csv=take.bvh</c>).
        /// </summary>
        public string Name
        {
            get
            {
                var folder = Path.GetFileName(Path.GetDirectoryName(Path.GetFullPath(Take)));
                var files = Path.GetFileName(Recording) + "=" + Path.GetFileName(Take);
                return string.IsNullOrEmpty(folder) ? files : folder + "/" + files;
            }
        }

        /// <inheritdoc/>
        public override string ToString() => Recording + "=" + Take;
    }
}
