using System;
using System.IO;
using TemporalIK.Inference;
using TemporalIK.Unity;
using UnityEditor.AssetImporters;
using UnityEngine;

namespace TemporalIK.Editor
{
    /// <summary>
    /// Imports a .onnx pose model as a <see cref="PoseModelAsset"/> holding its bytes, and checks it on import
    /// exactly as the runtime will (metadata, feature layout, graph inputs and outputs), so a model the runtime would
    /// refuse is reported here as an import warning with the reason, and shown in its inspector, rather than only when
    /// entering Play mode.
    /// </summary>
    /// <remarks>
    /// com.github.asus4.onnxruntime does not import .onnx files. Unity Sentis (com.unity.sentis, or
    /// com.unity.ai.inference) does; when it is installed this importer only registers as an alternative (pick
    /// "OnnxModelImporter" in a model's importer drop-down), because two importers that both claim an extension
    /// are both refused.
    /// </remarks>
#if TEMPORALIK_ONNX_CLAIMED
    [ScriptedImporter(Version, new string[0], new[] { "onnx" })]
#else
    [ScriptedImporter(Version, "onnx")]
#endif
    [HelpURL(HelpUrls.Api + "#posemodelasset")]
    public sealed class OnnxModelImporter : ScriptedImporter
    {
        // The package version (0.6.0 as 600): the checks are the runtime's, which a new release may change, so every
        // release re-imports the models and no message of an older version stays (a repository test keeps it so).
        const int Version = 600;

        /// <summary>Identifier of the imported model object; stable across reimports.</summary>
        public const string ModelIdentifier = "model";

        /// <inheritdoc/>
        public override void OnImportAsset(AssetImportContext ctx)
        {
            string path = ctx.assetPath;
            byte[] bytes;
            try
            {
                bytes = File.ReadAllBytes(path);
            }
            catch (IOException e)
            {
                ctx.LogImportError($"{path}: cannot read the file: {e.Message}");
                return;
            }

            var asset = ScriptableObject.CreateInstance<PoseModelAsset>();
            asset.name = Path.GetFileNameWithoutExtension(path);
            string metadata = "", problem = "";
            try
            {
                using var predictor = new PosePredictor(bytes, Path.GetFileName(path));
                var m = predictor.Metadata;
                metadata = m.Json.ToJson(true);
                asset.SetSummary((float)m.FrameRate, m.FeatureName, m.InputSize, m.OutputSize, m.Layers, m.Hidden,
                    m.ReferenceBodySize, m.ReferenceSkeleton.JointCount);
            }
            catch (ModelException e)
            {
                // A warning, not an error: the asset still imports (so the package's own test fixtures of bad models
                // do not show as broken imports) and a driver given it refuses it with the same message.
                problem = e.Message;
                ctx.LogImportWarning(e.Message);
            }
            catch (OnnxRuntimeUnavailableException e)
            {
                // The model is kept; only the editor-side check is missing.
                ctx.LogImportWarning($"{path}: the model was not checked. {e.Message}");
            }
            asset.Set(bytes, metadata, problem);
            ctx.AddObjectToAsset(ModelIdentifier, asset);
            ctx.SetMainObject(asset);
        }
    }
}
