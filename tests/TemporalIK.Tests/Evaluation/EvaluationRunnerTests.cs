using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Fixtures;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Tests.Evaluation
{
    /// <summary>
    /// The evaluation as a library, called from code as a notebook would: the package's sample clip, the small fixture
    /// model (its figures mean nothing) and the rest-pose baseline (whose head sits on the tracked head by design).
    /// </summary>
    public class EvaluationRunnerTests
    {
        static string Samples => TestData.PackageFile(Path.Combine("Samples~", "Mocap Playback"));

        sealed class Recorder<T> : IProgress<T>
        {
            public List<T> Reports { get; } = new List<T>();

            public void Report(T value) => Reports.Add(value);
        }

        // The rest-pose baseline, remembering the proportions it was told.
        sealed class ToldProportions : IPoseEstimator, IProportionsAware
        {
            readonly RestPoseBaseline m_Rest;

            public ToldProportions(RestPoseBaseline rest) => m_Rest = rest;

            public BodyProportions Told { get; private set; }

            public string Name => "told";

            public float BodySize { set => m_Rest.BodySize = value; }

            public CanonicalPose Pose => m_Rest.Pose;

            public void Reset() => m_Rest.Reset();

            public void Step(in TrackerFrame frame) => m_Rest.Step(frame);

            public void SetProportions(BodyProportions proportions) => Told = proportions;

            public void Dispose() => m_Rest.Dispose();
        }

        [TestCase(EvaluationBody.TPose, true, false)]
        [TestCase(EvaluationBody.Full, true, true)]
        [TestCase(EvaluationBody.None, false, false)]
        public void EstimatorsAreToldWhatACalibrationWouldTellOfEachPerformer(EvaluationBody body, bool arm, bool hips)
        {
            using var model = new ModelEstimator("model", ModelFixtures.PathOf(ModelFixtures.HeadAligned));
            var metadata = model.Predictor.Metadata;
            using var told = new ToldProportions(new RestPoseBaseline(metadata.ReferenceSkeleton,
                metadata.ReferenceBodySize));
            var runner = new EvaluationRunner(metadata.FrameRate) { Body = body };
            runner.Run(new[] { Samples }, new IPoseEstimator[] { told });
            var clip = Directory.GetFiles(Samples, "*.bvh").Single();
            var own = BodyProportions.FromRestPose(CanonicalMotionLoader.Load(clip).Skeleton);
            Assert.That(told.Told.ArmSpan, Is.EqualTo(arm ? own.ArmSpan : 0f));
            Assert.That(told.Told.HipHeight, Is.EqualTo(hips ? own.HipHeight : 0f));
        }

        [Test]
        public void EveryEstimatorIsScoredOnEveryMotion_AndEachMotionIsReported()
        {
            using var model = new ModelEstimator("model", ModelFixtures.PathOf(ModelFixtures.HeadAligned));
            var metadata = model.Predictor.Metadata;
            using var rest = new RestPoseBaseline(metadata.ReferenceSkeleton, metadata.ReferenceBodySize);
            var runner = new EvaluationRunner(metadata.FrameRate) { Skeleton = EvaluationSkeleton.Estimator };
            var progress = new Recorder<EvaluationProgress>();

            var results = runner.Run(new[] { Samples }, new IPoseEstimator[] { model, rest }, progress);

            var clip = Directory.GetFiles(Samples, "*.bvh").Single();
            int ticks = MotionResampler.Resample(CanonicalMotionLoader.Load(clip), metadata.FrameRate).FrameCount;
            Assert.That(results.Estimators, Is.EqualTo(new[] { "model", "rest pose" }));
            Assert.That(results.Folders.Select(f => f.Name), Is.EqualTo(new[] { "Mocap Playback" }));
            var motion = results.Motions.Single();
            Assert.That(motion.Name, Is.EqualTo(Path.GetFileName(clip)));
            Assert.That(motion.Frames, Is.EqualTo(ticks));
            Assert.That(results.Overall.Accumulators.Select(a => a.FrameCount), Is.All.EqualTo(ticks));
            var report = progress.Reports.Single();
            Assert.That((report.MotionsDone, report.MotionCount, report.Motion), Is.EqualTo((1, 1, motion.Name)));

            var restFigures = results.Overall.Accumulators[1].Summarize();
            Assert.That(restFigures.DeviceDistanceCm[0], Is.LessThan(0.01), "the rest pose hangs from the head");
            Assert.That(restFigures.MeanJointPositionErrorCm, Is.GreaterThan(1), "and is no walk");
            var json = EvaluationReport.Json(results);
            Assert.That(json["folders"]["all"]["rest pose"]["deviceDistanceCm"]["head"].GetValue<double>(),
                Is.EqualTo(restFigures.DeviceDistanceCm[0]));
            Assert.That(EvaluationReport.Markdown(results, "sample"),
                Does.Contain("| rest pose |").And.Contain("| " + motion.Name + " |"));
        }

        [Test]
        public void AFolderWithoutMocapFilesIsRefusedNamingIt()
        {
            var empty = Path.Combine(Path.GetTempPath(), "temporalik-eval-empty-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(empty);
            try
            {
                var runner = new EvaluationRunner(50);
                Assert.That(() => runner.Run(new[] { empty }, Array.Empty<IPoseEstimator>()),
                    Throws.InstanceOf<FileNotFoundException>()
                        .With.Message.Contains(empty).And.Message.Contains("no .bvh or .amc file"));
            }
            finally
            {
                Directory.Delete(empty);
            }
        }
    }
}
