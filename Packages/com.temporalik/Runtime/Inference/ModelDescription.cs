using System;
using System.Collections.Generic;
using System.Linq;
using Microsoft.ML.OnnxRuntime;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Inference
{
    /// <summary>
    /// What a model says about itself in its <c>temporalik</c> metadata entry (Documentation~/model-format.md),
    /// checked against its graph: format and version, frame rate, feature layout, reference skeleton, LSTM size.
    /// <see cref="Read"/> refuses a model the runtime cannot honour with a <see cref="ModelException"/> that names
    /// the model and the problem. (Named so that it does not clash with ONNX Runtime's own <c>ModelMetadata</c> in
    /// code that imports both namespaces.)
    /// </summary>
    public sealed class ModelDescription
    {
        /// <summary>The metadata_props key of the JSON entry.</summary>
        public const string Key = "temporalik";

        /// <summary>The value of <c>format</c>.</summary>
        public const string FormatName = "temporalik-model";

        /// <summary>The <c>formatVersion</c> this runtime reads.</summary>
        public const int SupportedFormatVersion = 1;

        ModelDescription(string modelName, JsonValue json, int formatVersion, double frameRate, JsonValue features,
            string featureName,
            int inputSize, int outputSize, Skeleton skeleton, float bodySize, int layers, int hidden)
        {
            ModelName = modelName;
            Json = json;
            FormatVersion = formatVersion;
            FrameRate = frameRate;
            Features = features;
            TakesProportions = HasProportionInputs(features);
            FeatureName = featureName;
            InputSize = inputSize;
            OutputSize = outputSize;
            ReferenceSkeleton = skeleton;
            ReferenceBodySize = bodySize;
            Layers = layers;
            Hidden = hidden;
        }

        /// <summary>The model's name as given (its file name), used in messages.</summary>
        public string ModelName { get; }

        /// <summary>The whole metadata object (training, metrics, licence and what else the exporter wrote).</summary>
        public JsonValue Json { get; }

        /// <summary><c>formatVersion</c>.</summary>
        public int FormatVersion { get; }

        /// <summary>Ticks per second the model was trained at: it must be stepped at this rate.</summary>
        public double FrameRate { get; }

        /// <summary>The feature layout object (<c>features</c>).</summary>
        public JsonValue Features { get; }

        /// <summary>The feature configuration's name ("head-aligned", "paper").</summary>
        public string FeatureName { get; }

        /// <summary>Features per tick (F_in), the same in the layout and the graph.</summary>
        public int InputSize { get; }

        /// <summary>Outputs per tick (F_out), the same in the layout and the graph.</summary>
        public int OutputSize { get; }

        /// <summary>
        /// The canonical skeleton the outputs are posed on, at body size 1 (scale it by a body size for metres).
        /// </summary>
        public Skeleton ReferenceSkeleton { get; }

        /// <summary>The training bodies' mean body size in metres: the default before calibration.</summary>
        public float ReferenceBodySize { get; }

        /// <summary>
        /// Whether the network takes the wearer's proportions as inputs (layout fields of kind <c>proportion</c>);
        /// only then are poses put on a skeleton of the wearer's proportions, as the network was trained.
        /// </summary>
        public bool TakesProportions { get; }

        /// <summary>
        /// Whether poses for a wearer of <paramref name="proportions"/> go on a skeleton reshaped to them: the network
        /// takes proportions and at least one is known (otherwise the scaled reference serves).
        /// </summary>
        public bool ShapesSkeleton(BodyProportions proportions) => TakesProportions && !proportions.IsUnknown;

        static bool HasProportionInputs(JsonValue features)
        {
            var inputs = features["input"];
            for (int i = 0; i < inputs.Count; i++)
                if (inputs[i].TryGet("kind", out var kind) && kind.Kind == JsonKind.String
                    && kind.AsString() == "proportion")
                    return true;
            return false;
        }

        /// <summary>
        /// The skeleton poses are put on for a wearer of <paramref name="bodySize"/> metres and
        /// <paramref name="proportions"/>: the reference scaled to the body size, and reshaped to the proportions when
        /// the network takes them (<see cref="TakesProportions"/>), as far as they are known.
        /// </summary>
        public Skeleton SkeletonFor(float bodySize, BodyProportions proportions)
        {
            var scaled = Core.Features.ReferenceSkeleton.Scale(ReferenceSkeleton, bodySize);
            return ShapesSkeleton(proportions) ? proportions.Apply(scaled) : scaled;
        }

        /// <summary>LSTM layers (<c>lstm.layers</c>, the graph's state tensors agree).</summary>
        public int Layers { get; }

        /// <summary>Hidden units per layer (<c>lstm.hidden</c>, the graph's state tensors agree).</summary>
        public int Hidden { get; }

        /// <summary>
        /// Precision of the LSTM weights (<c>weights</c>): "float32" when the metadata says nothing, "int8" when
        /// every LSTM layer runs as ONNX Runtime's <c>com.microsoft.DynamicQuantizeLSTM</c> with int8 weights
        /// (training/quantize.py), "mixed" when some do.
        /// </summary>
        public string Weights =>
            Json.TryGet("weights", out var v) && v.Kind == JsonKind.String ? v.AsString() : "float32";

        /// <summary>For a quantised model, the float model it was made from and how (<c>quantizedFrom</c>: file,
        /// sha256, bytes, operator, scheme, layers); null for a float model.</summary>
        public JsonValue QuantizedFrom =>
            Json.TryGet("quantizedFrom", out var v) && v.Kind == JsonKind.Object ? v : null;

        /// <summary>The licence the exporter recorded, or null.</summary>
        public string License => Json.TryGet("license", out var v) && v.Kind == JsonKind.String ? v.AsString() : null;

        /// <summary>A fresh feature configuration (one stream of ticks) for this model's layout.</summary>
        public IFeatureSet CreateFeatureSet() => FeatureSetFactory.Create(Features);

        /// <summary>Reads and checks the metadata of a loaded model against its graph.</summary>
        /// <param name="session">The model's session.</param>
        /// <param name="modelName">The model's file name, for messages.</param>
        /// <exception cref="ModelException">The model breaks the contract; the message says how.</exception>
        public static ModelDescription Read(InferenceSession session, string modelName)
        {
            if (session == null) throw new ArgumentNullException(nameof(session));
            modelName ??= "(model)";
            Dictionary<string, string> map;
            try
            {
                map = session.ModelMetadata.CustomMetadataMap;
            }
            catch (OnnxRuntimeException e)
            {
                throw new ModelException(modelName, "ONNX Runtime cannot read its metadata: " + e.Message, e);
            }
            if (!map.TryGetValue(Key, out var text))
            {
                string keys = map.Count == 0 ? "none"
                    : string.Join(", ", map.Keys.OrderBy(k => k, StringComparer.Ordinal));
                throw new ModelException(modelName,
                    $"it has no '{Key}' entry in its metadata_props (entries: {keys}); " +
                    "a model for this runtime is exported with one (see Documentation~/model-format.md)");
            }
            var graph = GraphSignature.Read(session, modelName);
            try
            {
                return Parse(text, modelName, graph);
            }
            catch (JsonFormatException e)
            {
                throw new ModelException(modelName, $"its '{Key}' metadata: " + e.Message, e);
            }
        }

        /// <summary>The checks of <see cref="Read"/> on the metadata text alone, against a given graph signature (the
        /// fuzz target's way in without an ONNX file); a malformed document raises <see cref="JsonFormatException"/>,
        /// which <see cref="Read"/> wraps in a <see cref="ModelException"/>.</summary>
        internal static ModelDescription Parse(string text, string modelName, in GraphSignature graph)
        {
            var json = JsonValue.Parse(text, $"{modelName} metadata '{Key}'");
            if (json.Kind != JsonKind.Object) throw json.Error("expected a JSON object");

            var format = json["format"];
            if (format.Kind != JsonKind.String || format.AsString() != FormatName)
                throw new ModelException(modelName,
                    $"its metadata format is {format.ToJson(false)}, expected \"{FormatName}\"");
            var versionJson = json["formatVersion"];
            int version = versionJson.AsInt();
            if (version != SupportedFormatVersion)
                throw new ModelException(modelName, version > SupportedFormatVersion
                    ? $"its metadata formatVersion is {version}, newer than this runtime reads " +
                    $"({SupportedFormatVersion}); update the package"
                    : $"its metadata formatVersion is {version}; this runtime reads {SupportedFormatVersion}");

            var rateJson = json["frameRate"];
            double frameRate = rateJson.AsDouble();
            if (!(frameRate >= 1 && frameRate <= 1000))
                throw rateJson.Error($"expected a frame rate between 1 and 1000 ticks per second, found {frameRate}");

            if (json.TryGet("normalization", out var normalization)
                && (normalization.Kind != JsonKind.String || normalization.AsString() != "baked"))
                throw new ModelException(modelName,
                    $"its normalization is {normalization.ToJson(false)}; this runtime needs it baked into the graph " +
                    "(\"baked\")");

            var features = json["features"];
            IFeatureSet set;
            try
            {
                set = FeatureSetFactory.Create(features);
            }
            catch (JsonFormatException e)
            {
                throw new ModelException(modelName, "its feature layout cannot be honoured: " + e.Message, e);
            }
            if (graph.InputSize != set.InputSize)
                throw new ModelException(modelName,
                    $"input '{GraphSignature.X}' has {graph.InputSize} features but its metadata layout '{set.Name}' " +
                    $"needs {set.InputSize}");
            if (graph.OutputSize != set.OutputSize)
                throw new ModelException(modelName,
                    $"output '{GraphSignature.Y}' has {graph.OutputSize} values per tick but its metadata layout " +
                    $"'{set.Name}' decodes {set.OutputSize}");

            var lstm = json["lstm"];
            int layers = lstm["layers"].AsInt(), hidden = lstm["hidden"].AsInt();
            if (layers != graph.Layers || hidden != graph.Hidden)
                throw new ModelException(modelName,
                    $"its metadata says lstm {layers} x {hidden} but the graph's state tensors are {graph.Layers} " +
                    $"layers x {graph.Hidden} hidden units");

            var skeletonJson = json["skeleton"];
            var skeleton = Core.Features.ReferenceSkeleton.FromJson(skeletonJson, out float bodySize);
            if (skeleton.JointCount != CanonicalSkeleton.JointCount)
                throw skeletonJson.Error(
                    $"expected the {CanonicalSkeleton.JointCount}-joint canonical skeleton, found " +
                    $"{skeleton.JointCount} joints");
            for (int j = 0; j < CanonicalSkeleton.JointCount; j++)
            {
                if (skeleton.JointNames[j] != CanonicalSkeleton.JointNames[j]
                    || skeleton.Parents[j] != CanonicalSkeleton.Parents[j])
                    throw skeletonJson.Error(
                        $"joint {j} is {skeleton.JointNames[j]} (parent {skeleton.Parents[j]}); the canonical " +
                        "skeleton has " +
                        $"{CanonicalSkeleton.JointNames[j]} (parent {CanonicalSkeleton.Parents[j]}) there");
            }
            if (!BodySize.IsPlausible(bodySize))
                throw skeletonJson["bodySize"].Error(
                    "expected a reference body size (standing head height) between 0.5 and 3 metres, found " +
                    $"{bodySize}");

            return new ModelDescription(modelName, json, version, frameRate, features, set.Name, set.InputSize,
                set.OutputSize,
                skeleton, bodySize, layers, hidden);
        }
    }
}
