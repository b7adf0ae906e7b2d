using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.Json;
using Microsoft.ML.OnnxRuntime;
using NUnit.Framework;
using TemporalIK.Cli;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// The contract between the Python trainer and the C# runtime (issue 10 item 8): <c>temporalik dataset build</c>
    /// on the sample walk, a few seconds of training, ONNX export, then the runtime's <see cref="PosePredictor"/>
    /// loads the model (its metadata checked against the graph) and predicts, and ONNX Runtime reproduces what
    /// torch computed for the reference inputs the exporter wrote beside the model.
    /// Needs Debian's python3-torch and python3-onnx (installed by .ci/run); skips cleanly without them.
    /// </summary>
    [TestFixture]
    public class TrainingEndToEndTests
    {
        string m_Work;
        string m_Model;

        static string Python => Environment.GetEnvironmentVariable("TEMPORALIK_PYTHON") ?? "/usr/bin/python3";

        static string Training => Path.Combine(TestData.RepoRoot, "training");

        static string Walk => TestData.PackageFile("Samples~/Mocap Playback/walk.bvh");

        JsonElement DatasetValue(string key)
        {
            using var dataset = JsonDocument.Parse(File.ReadAllText(Path.Combine(m_Work, "data", "dataset.json")));
            return dataset.RootElement.GetProperty(key).Clone();
        }

        [Test]
        public void ThePosePredictorLoadsTheTrainedModelAndPredictsAWholeBody()
        {
            using var predictor = PosePredictor.Load(m_Model);
            Assert.That(predictor.Metadata.FeatureName,
                Is.EqualTo(DatasetValue("features").GetProperty("name").GetString()));
            Assert.That(predictor.Metadata.InputSize, Is.EqualTo(DatasetValue("inputSize").GetInt32()));
            Assert.That(predictor.Metadata.OutputSize, Is.EqualTo(DatasetValue("outputSize").GetInt32()));

            var recording = new TrackerSynthesizer().Synthesize(CanonicalMotionLoader.Load(Walk));
            var motion = predictor.PredictRecording(recording);

            Assert.That(motion.FrameRate, Is.EqualTo(predictor.FrameRate));
            Assert.That(motion.FrameCount,
                Is.EqualTo((int)Math.Floor(recording.Duration * predictor.FrameRate + 1e-6) + 1).Within(1));
            Assert.That(motion.Skeleton.JointCount, Is.EqualTo(CanonicalSkeleton.JointCount));
            Assert.That(predictor.ModelFaults, Is.EqualTo(0));
        }

        [OneTimeSetUp]
        public void TrainTinyModel()
        {
            if (TestData.RepoRoot == null) Assert.Ignore("not in a repository checkout");
            var probe = RunPython(TimeSpan.FromSeconds(60), "-c", "import torch, onnx");
            if (probe.ExitCode != 0)
                Assert.Ignore($"{Python} has no torch/onnx (install python3-torch python3-onnx): {probe.Output}");

            m_Work = Path.Combine(Path.GetTempPath(), "temporalik-e2e-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Work);
            Assert.That(Program.BuildRoot().Parse(new[] { "dataset", "build", Walk, "-o", Path.Combine(m_Work, "data"),
                "--mirror", "--yaw-copies", "2", "--jobs", "1" }).Invoke(), Is.EqualTo(0), "dataset build");
            var train = RunPython(TimeSpan.FromSeconds(600), Path.Combine(Training, "train.py"), "--smoke",
                "--set", "position_loss=1", "--train", Path.Combine(m_Work, "data"), "--val",
                Path.Combine(m_Work, "data"), "--out", Path.Combine(m_Work, "run"));
            Assert.That(train.ExitCode, Is.EqualTo(0), train.Output);
            m_Model = Path.Combine(m_Work, "run", "model.onnx");
        }

        [OneTimeTearDown]
        public void RemoveWork()
        {
            if (m_Work != null && Directory.Exists(m_Work)) Directory.Delete(m_Work, true);
        }

        [Test]
        public void TheExportedModelDescribesItselfInTemporalikMetadata()
        {
            using var session = new InferenceSession(m_Model);
            Assert.That(session.ModelMetadata.CustomMetadataMap.ContainsKey("temporalik"), Is.True);
            using var meta = JsonDocument.Parse(session.ModelMetadata.CustomMetadataMap["temporalik"]);
            var root = meta.RootElement;
            Assert.That(root.GetProperty("format").GetString(), Is.EqualTo("temporalik-model"));
            Assert.That(root.GetProperty("formatVersion").GetInt32(), Is.EqualTo(1));
            Assert.That(root.GetProperty("normalization").GetString(), Is.EqualTo("baked"));
            Assert.That(root.GetProperty("frameRate").GetDouble(), Is.EqualTo(DatasetValue("frameRate").GetDouble()));
            Assert.That(root.GetProperty("training").GetProperty("epochs").GetInt32(), Is.EqualTo(2));
            Assert.That(root.GetProperty("license").GetString(), Does.Contain("mocap.cs.cmu.edu"),
                "the sample walk is CMU motion");
            Assert.That(root.GetProperty("training").GetProperty("losses").GetProperty("space").GetString(),
                Does.Contain("joint position"),
                "the position loss read the positionMap that the C# builder wrote");
            foreach (var key in new[] { "features", "skeleton" })
                Assert.That(JsonSerializer.Serialize(root.GetProperty(key)),
                    Is.EqualTo(JsonSerializer.Serialize(DatasetValue(key))),
                    $"{key} is copied verbatim from dataset.json");
        }

        [Test]
        public void TheGraphHasTheContractsInputsAndOutputs()
        {
            using var session = new InferenceSession(m_Model);
            using var meta = JsonDocument.Parse(session.ModelMetadata.CustomMetadataMap["temporalik"]);
            int layers = meta.RootElement.GetProperty("lstm").GetProperty("layers").GetInt32();
            int hidden = meta.RootElement.GetProperty("lstm").GetProperty("hidden").GetInt32();

            Assert.That(session.InputMetadata.Keys, Is.EqualTo(new[] { "x", "h0", "c0" }));
            Assert.That(session.OutputMetadata.Keys, Is.EqualTo(new[] { "y", "hn", "cn" }));
            Assert.That(session.InputMetadata["x"].Dimensions,
                Is.EqualTo(new[] { -1, -1, DatasetValue("inputSize").GetInt32() }));
            Assert.That(session.InputMetadata["h0"].Dimensions, Is.EqualTo(new[] { layers, -1, hidden }));
            Assert.That(session.OutputMetadata["y"].Dimensions,
                Is.EqualTo(new[] { -1, -1, DatasetValue("outputSize").GetInt32() }));
            Assert.That(session.OutputMetadata["cn"].Dimensions, Is.EqualTo(new[] { layers, -1, hidden }));
        }

        [Test]
        public void OnnxRuntimeReproducesTorchOnTheReferenceInputs()
        {
            using var reference =
                JsonDocument.Parse(File.ReadAllText(Path.Combine(m_Work, "run", "model.reference.json")));
            var inputs = reference.RootElement.GetProperty("inputs");
            var expected = reference.RootElement.GetProperty("outputs");
            float tolerance = reference.RootElement.GetProperty("tolerance").GetSingle();

            using var session = new InferenceSession(m_Model);
            var names = new[] { "x", "h0", "c0" };
            var values = names.Select(n => Tensor(inputs.GetProperty(n))).ToArray();
            try
            {
                using var results = session.Run(new RunOptions(), names, values, new[] { "y", "hn", "cn" });
                var outputNames = new[] { "y", "hn", "cn" };
                for (int i = 0; i < outputNames.Length; i++)
                {
                    var want = expected.GetProperty(outputNames[i]);
                    var got = results[i].GetTensorDataAsSpan<float>().ToArray();
                    Assert.That(results[i].GetTensorTypeAndShape().Shape,
                        Is.EqualTo(want.GetProperty("shape").EnumerateArray().Select(e => e.GetInt64()).ToArray()),
                        outputNames[i]);
                    Assert.That(got, Is.EqualTo(Floats(want)).Within(tolerance), outputNames[i]);
                }
            }
            finally
            {
                foreach (var v in values) v.Dispose();
            }
        }

        [Test]
        public void SteppingFrameByFrameWithCarriedStateMatchesTheWholeSequence()
        {
            using var reference =
                JsonDocument.Parse(File.ReadAllText(Path.Combine(m_Work, "run", "model.reference.json")));
            var x = reference.RootElement.GetProperty("inputs").GetProperty("x");
            var shape = x.GetProperty("shape").EnumerateArray().Select(e => (int)e.GetInt64()).ToArray();
            int seq = shape[1], features = shape[2];
            var all = Floats(x);
            var first = all.Take(seq * features).ToArray(); // batch row 0 starts from zero state
            var wantY = Floats(reference.RootElement.GetProperty("outputs").GetProperty("y"));
            int outputs = wantY.Length / (shape[0] * seq);

            using var session = new InferenceSession(m_Model);
            var hShape = session.InputMetadata["h0"].Dimensions.Select(d => d < 0 ? 1L : d).ToArray();
            var h = new float[hShape.Aggregate(1L, (a, b) => a * b)];
            var c = new float[h.Length];
            for (int t = 0; t < seq; t++)
            {
                using var xv = OrtValue.CreateTensorValueFromMemory(first.Skip(t * features).Take(features).ToArray(),
                    new long[] { 1, 1, features });
                using var hv = OrtValue.CreateTensorValueFromMemory(h, hShape);
                using var cv = OrtValue.CreateTensorValueFromMemory(c, hShape);
                using var results = session.Run(new RunOptions(), new[] { "x", "h0", "c0" }, new[] { xv, hv, cv },
                    new[] { "y", "hn", "cn" });
                var y = results[0].GetTensorDataAsSpan<float>().ToArray();
                Assert.That(y, Is.EqualTo(wantY.Skip(t * outputs).Take(outputs).ToArray()).Within(1e-4), $"frame {t}");
                h = results[1].GetTensorDataAsSpan<float>().ToArray();
                c = results[2].GetTensorDataAsSpan<float>().ToArray();
            }
        }

        [Test]
        public void ThePythonTrainerPassesItsOwnSpecifications()
        {
            // training/tests is a package: "-t training" puts training/ on sys.path, where temporalik_train lives.
            var run = RunPython(TimeSpan.FromSeconds(600), "-m", "unittest", "discover",
                "-s", Path.Combine(Training, "tests"), "-t", Training);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Output);
            Assert.That(run.Output, Does.Match(@"Ran [1-9][0-9]* tests? in"), "unittest found the specifications");
        }

        static OrtValue Tensor(JsonElement t) =>
            OrtValue.CreateTensorValueFromMemory(Floats(t),
                t.GetProperty("shape").EnumerateArray().Select(e => e.GetInt64()).ToArray());

        static float[] Floats(JsonElement t) =>
            t.GetProperty("data").EnumerateArray().Select(e => e.GetSingle()).ToArray();

        static (int ExitCode, string Output) RunPython(TimeSpan timeout, params string[] args)
        {
            var start = new ProcessStartInfo(Python)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            start.ArgumentList.Add("-s");
            foreach (var a in args) start.ArgumentList.Add(a);
            // The CLI built beside these tests: tests/test_init_from_model.py runs the shipped model through it.
            if (Environment.GetEnvironmentVariable("TEMPORALIK_CLI") == null)
                start.Environment["TEMPORALIK_CLI"] = typeof(Program).Assembly.Location;
            try
            {
                using var p = Process.Start(start);
                var stdout = p.StandardOutput.ReadToEndAsync();
                var stderr = p.StandardError.ReadToEndAsync();
                if (!p.WaitForExit((int)timeout.TotalMilliseconds))
                {
                    p.Kill(true);
                    return (-1, $"{Python} {string.Join(" ", args)}: timed out after {timeout.TotalSeconds} s");
                }
                return (p.ExitCode, stdout.Result + stderr.Result);
            }
            catch (System.ComponentModel.Win32Exception e)
            {
                return (-1, $"{Python}: {e.Message}");
            }
        }
    }
}
