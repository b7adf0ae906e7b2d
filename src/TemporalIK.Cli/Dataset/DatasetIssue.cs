using TemporalIK.Core.Serialization;

namespace TemporalIK.Cli.Dataset
{
    /// <summary>Something the builder repaired, dropped or rejected, for dataset.json and the console.</summary>
    public sealed class DatasetIssue
    {
        public const string Rejected = "rejected";
        public const string RootJump = "rootJump";
        public const string BelowFloor = "belowFloor";
        public const string TooShort = "tooShort";

        public DatasetIssue(string source, string kind, int frame, string message, string action)
        {
            Source = source;
            Kind = kind;
            Frame = frame;
            Message = message;
            Action = action;
        }

        /// <summary>The file, relative to its input folder's parent (e.g. cmu-train/01_07.bvh).</summary>
        public string Source { get; }

        /// <summary><see cref="Rejected"/>, <see cref="RootJump"/>, <see cref="BelowFloor"/> or <see cref="TooShort"/>.</summary>
        public string Kind { get; }

        /// <summary>Frame number in the file (counting the synthetic first frame where the rig has one), or -1.</summary>
        public int Frame { get; }

        public string Message { get; }

        /// <summary>What the builder did: repaired, split, lifted, dropped, skipped the file.</summary>
        public string Action { get; }

        public JsonValue ToJson()
        {
            var obj = JsonValue.NewObject().Set("source", Source).Set("kind", Kind);
            if (Frame >= 0) obj.Set("frame", Frame);
            return obj.Set("message", Message).Set("action", Action);
        }

        public override string ToString() => Frame >= 0 ? $"{Source} frame {Frame}: {Message} ({Action})" : $"{Source}: {Message} ({Action})";
    }
}
