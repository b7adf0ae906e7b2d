using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Text.Json.Nodes;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// Evaluation results as Markdown tables and JSON (a chart is the caller's to draw from the same results).
    /// </summary>
    public static class EvaluationReport
    {
        /// <summary>File name of the Markdown report <see cref="WriteAll"/> writes.</summary>
        public const string MarkdownFile = "eval.md";

        /// <summary>File name of the JSON report <see cref="WriteAll"/> writes.</summary>
        public const string JsonFile = "eval.json";

        static string F(double v, int digits = 2) => v.ToString("F" + digits, CultureInfo.InvariantCulture);

        static string Pct(double fraction) => (100 * fraction).ToString("F1", CultureInfo.InvariantCulture);

        /// <summary>A figure that may be undefined (an estimator without contacts): "–" then.</summary>
        public static string Opt(double? v, int digits = 2) => v.HasValue ? F(v.Value, digits) : "–";

        /// <summary>
        /// The report as Markdown: per folder and overall, the position, rotation, device and jitter figures, the
        /// device, contact and floor figures, and the foot contact figures of every estimator; then the first estimator
        /// per motion; then every estimator per joint.
        /// </summary>
        public static string Markdown(EvaluationResults results, string title)
        {
            var sb = new StringBuilder();
            sb.AppendLine($"# {title}").AppendLine();
            sb.AppendLine($"Stepped tick by tick at {F(results.FrameRate, 0)} Hz with carried state, from a fresh " +
                "state per motion; inputs synthesised from the mocap by FK. Positions in cm, rotations in degrees " +
                "(local; Euler = the report's Table 4.2 mean absolute channel difference, Unity's order; " +
                "geodesic = angle between rotations), jitter = mean jerk in m/s³. Second table: a hand is " +
                "reachable when the predicted arm (Arm to Hand) is long enough for its device; a true foot " +
                "joint (Foot, ToeBase) is in contact within " +
                $"{PoseErrorAccumulator.ContactHeight * 100:0} cm of its standing height and slower than " +
                $"{PoseErrorAccumulator.ContactSpeed:0.##} m/s; skating = the predicted joint's speed over " +
                "the floor then; penetration = the deepest foot joint below its standing height. Third table: " +
                "contacts against the mocap's labels (FootContactLabels: a foot joint near its local support and " +
                "slow), per foot and frame (a foot is in contact when its heel or toe is): the model's contacts " +
                $"(probability above {FootContactAccumulator.Threshold:0.#}) or, with grounding, its foot locks; " +
                "contact s = their mean duration; skating = the predicted Foot and ToeBase joints' speed over the " +
                "floor while their true joints are labelled in contact (the mocap's own in brackets).").AppendLine();
            foreach (var g in results.Folders.Append(results.Overall))
            {
                sb.AppendLine($"## {g.Name} ({g.Accumulators[0].FrameCount} frames)").AppendLine();
                sb.AppendLine("| estimator | joints | lower body | hips | head dev. | left dev. | right dev. | " +
                              "rot. Euler | rot. geodesic | jitter (truth) |");
                sb.AppendLine("|---|---|---|---|---|---|---|---|---|---|");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var s = g.Accumulators[e].Summarize();
                    sb.AppendLine($"| {results.Estimators[e]} | {F(s.MeanJointPositionErrorCm)} | " +
                                  $"{F(s.LowerBodyPositionErrorCm)} | {F(s.HipPositionErrorCm)} | " +
                                  $"{F(s.DeviceDistanceCm[0])} | {F(s.DeviceDistanceCm[1])} | " +
                                  $"{F(s.DeviceDistanceCm[2])} | {F(s.MeanEulerErrorDeg)} | " +
                                  $"{F(s.MeanGeodesicErrorDeg)} | {F(s.JitterPredicted, 1)} ({F(s.JitterTruth, 1)}) |");
                }
                sb.AppendLine();
                sb.AppendLine("| estimator | on device ≤ 0.5 cm, head / left / right (% of reachable frames) | " +
                              "hands reachable % | device cm when reachable | foot skating cm/s (truth) | " +
                              "floor penetration cm (truth) | frames below floor % (truth) |");
                sb.AppendLine("|---|---|---|---|---|---|---|");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var s = g.Accumulators[e].Summarize();
                    sb.AppendLine($"| {results.Estimators[e]} | {Pct(s.PinnedFraction[0])} / " +
                                  $"{Pct(s.PinnedFraction[1])} / {Pct(s.PinnedFraction[2])} | " +
                                  $"{Pct(s.ReachableFraction[1])} / {Pct(s.ReachableFraction[2])} | " +
                                  $"{F(s.ReachableDeviceDistanceCm[0])} / {F(s.ReachableDeviceDistanceCm[1])} / " +
                                  $"{F(s.ReachableDeviceDistanceCm[2])} | " +
                                  $"{F(s.FootSkatingCmPerS, 1)} ({F(s.FootSkatingTruthCmPerS, 1)}) | " +
                                  $"{F(s.FloorPenetrationCm)} ({F(s.FloorPenetrationTruthCm)}) | " +
                                  $"{Pct(s.PenetratingFrameFraction)} ({Pct(s.PenetratingFrameFractionTruth)}) |");
                }
                sb.AppendLine();
                sb.AppendLine("| estimator | contact precision | contact recall | contact s (count) | " +
                              "skating in true contact cm/s (mocap) | true contact % |");
                sb.AppendLine("|---|---|---|---|---|---|");
                for (int e = 0; e < results.Estimators.Count; e++)
                {
                    var c = g.Contacts[e].Summarize();
                    sb.AppendLine($"| {results.Estimators[e]} | {Opt(c.Precision, 3)} | {Opt(c.Recall, 3)} | " +
                                  $"{Opt(c.MeanContactSeconds)} ({c.ContactCount}) | " +
                                  $"{F(c.SkatingCmPerS, 1)} ({F(c.SkatingTruthCmPerS, 1)}) | " +
                                  $"{Pct(c.TrueContactFraction)} |");
                }
                sb.AppendLine();
            }
            sb.AppendLine($"## Per motion: {results.Estimators[0]}").AppendLine();
            sb.AppendLine("| folder | motion | frames | body size m | joints cm | lower body cm | hips cm | " +
                          "devices cm | jitter (truth) |");
            sb.AppendLine("|---|---|---|---|---|---|---|---|---|");
            foreach (var m in results.Motions)
            {
                var s = m.Accumulators[0].Summarize();
                sb.AppendLine($"| {m.FolderName} | {m.Name} | {m.Frames} | {F(m.BodySize)} | " +
                              $"{F(s.MeanJointPositionErrorCm)} | {F(s.LowerBodyPositionErrorCm)} | " +
                              $"{F(s.HipPositionErrorCm)} | {F(s.MeanDeviceDistanceCm)} | " +
                              $"{F(s.JitterPredicted, 1)} ({F(s.JitterTruth, 1)}) |");
            }
            sb.AppendLine().AppendLine("## Per joint (position cm / geodesic deg), all folders").AppendLine();
            sb.Append("| joint |");
            foreach (var e in results.Estimators) sb.Append($" {e} |");
            sb.AppendLine().Append("|---|");
            foreach (var _ in results.Estimators) sb.Append("---|");
            sb.AppendLine();
            var summaries = results.Overall.Accumulators.Select(a => a.Summarize()).ToList();
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
            {
                sb.Append($"| {CanonicalSkeleton.JointNames[j]} |");
                foreach (var s in summaries)
                    sb.Append($" {F(s.JointPositionErrorCm[j], 1)} / {F(s.JointGeodesicErrorDeg[j], 1)} |");
                sb.AppendLine();
            }
            return sb.ToString();
        }

        /// <summary>
        /// The report as JSON: frame rate, estimator names, a <see cref="Summary"/> per estimator (with its
        /// <see cref="Contacts"/> as "contacts") for every folder and overall ("all"), and per motion.
        /// </summary>
        public static JsonObject Json(EvaluationResults results)
        {
            var root = new JsonObject
            {
                ["frameRate"] = results.FrameRate,
                ["estimators"] = new JsonArray(results.Estimators.Select(e => (JsonNode)e).ToArray()),
            };
            var folders = new JsonObject();
            foreach (var g in results.Folders.Append(results.Overall))
                folders[g.Name] = Estimators(results, g.Accumulators, g.Contacts);
            root["folders"] = folders;
            var motions = new JsonArray();
            foreach (var m in results.Motions)
                motions.Add(new JsonObject
                {
                    ["folder"] = m.FolderName, ["motion"] = m.Name, ["frames"] = m.Frames, ["bodySize"] = m.BodySize,
                    ["estimators"] = Estimators(results, m.Accumulators, m.Contacts),
                });
            root["motions"] = motions;
            return root;
        }

        static JsonObject Estimators(EvaluationResults results, PoseErrorAccumulator[] accumulators,
            FootContactAccumulator[] contacts)
        {
            var o = new JsonObject();
            for (int e = 0; e < accumulators.Length; e++)
            {
                var summary = Summary(accumulators[e].Summarize());
                summary["contacts"] = Contacts(contacts[e].Summarize());
                o[results.Estimators[e]] = summary;
            }
            return o;
        }

        /// <summary>
        /// One estimator's foot contact figures as JSON; those that need its contacts are null when it has none.
        /// </summary>
        public static JsonObject Contacts(FootContactSummary c) => new JsonObject
        {
            ["knownFrames"] = c.KnownFrameCount,
            ["precision"] = c.Precision,
            ["recall"] = c.Recall,
            ["predictedContactFraction"] = c.PredictedContactFraction,
            ["trueContactFraction"] = c.TrueContactFraction,
            ["contactCount"] = c.ContactCount,
            ["meanContactSeconds"] = c.MeanContactSeconds,
            ["skatingInContactCmPerS"] = c.SkatingCmPerS,
            ["skatingInContactTruthCmPerS"] = c.SkatingTruthCmPerS,
        };

        /// <summary>One estimator's figures as JSON, per-joint figures keyed by canonical joint name.</summary>
        public static JsonObject Summary(EvaluationSummary s)
        {
            JsonObject PerJoint(double[] v)
            {
                var o = new JsonObject();
                for (int j = 0; j < v.Length; j++) o[CanonicalSkeleton.JointNames[j]] = System.Math.Round(v[j], 3);
                return o;
            }
            return new JsonObject
            {
                ["frames"] = s.FrameCount,
                ["meanJointPositionErrorCm"] = s.MeanJointPositionErrorCm,
                ["lowerBodyPositionErrorCm"] = s.LowerBodyPositionErrorCm,
                ["hipPositionErrorCm"] = s.HipPositionErrorCm,
                ["deviceDistanceCm"] = Devices(s.DeviceDistanceCm),
                ["meanEulerErrorDeg"] = s.MeanEulerErrorDeg,
                ["meanGeodesicErrorDeg"] = s.MeanGeodesicErrorDeg,
                ["jitter"] = s.JitterPredicted,
                ["jitterTruth"] = s.JitterTruth,
                ["pinnedFraction"] = Devices(s.PinnedFraction),
                ["reachableFraction"] = Devices(s.ReachableFraction),
                ["reachableDeviceDistanceCm"] = Devices(s.ReachableDeviceDistanceCm),
                ["contactFraction"] = s.ContactFraction,
                ["footSkatingCmPerS"] = s.FootSkatingCmPerS,
                ["footSkatingTruthCmPerS"] = s.FootSkatingTruthCmPerS,
                ["floorPenetrationCm"] = s.FloorPenetrationCm,
                ["floorPenetrationTruthCm"] = s.FloorPenetrationTruthCm,
                ["penetratingFrameFraction"] = s.PenetratingFrameFraction,
                ["penetratingFrameFractionTruth"] = s.PenetratingFrameFractionTruth,
                ["jointPositionErrorCm"] = PerJoint(s.JointPositionErrorCm),
                ["jointGeodesicErrorDeg"] = PerJoint(s.JointGeodesicErrorDeg),
                ["jointEulerErrorDeg"] = PerJoint(s.JointEulerErrorDeg),
                ["jointJitter"] = PerJoint(s.JointJitter),
                ["jointJitterTruth"] = PerJoint(s.JointJitterTruth),
            };
        }

        static JsonObject Devices(double[] v) =>
            new JsonObject { ["head"] = v[0], ["leftHand"] = v[1], ["rightHand"] = v[2] };

        /// <summary>
        /// Writes <see cref="MarkdownFile"/> and <see cref="JsonFile"/> (indented) into <paramref name="directory"/>,
        /// creating it.
        /// </summary>
        public static void WriteAll(EvaluationResults results, string directory, string title)
        {
            Directory.CreateDirectory(directory);
            File.WriteAllText(Path.Combine(directory, MarkdownFile), Markdown(results, title));
            var json = Json(results).ToJsonString(new JsonSerializerOptions { WriteIndented = true });
            File.WriteAllText(Path.Combine(directory, JsonFile), json);
        }
    }
}
