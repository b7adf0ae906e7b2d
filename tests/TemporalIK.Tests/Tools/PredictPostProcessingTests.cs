using System;
using System.IO;
using System.Linq;
using System.Numerics;
using System.Text.Json;
using NUnit.Framework;
using TemporalIK.Cli;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Inference;
using TemporalIK.Tests.Fixtures;
using TemporalIK.Tests.Inference;
using TemporalIK.Tools.Prediction;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// <c>temporalik predict --post</c>: the recording stepped tick by tick and post-processed as the Unity driver
    /// shows it (<see cref="PostProcessedPrediction"/>), on the package's sample walk recording.
    /// </summary>
    public class PredictPostProcessingTests
    {
        string m_Dir;

        static string Walk => TestData.PackageFile("Samples~/Mocap Playback/walk.trackers.csv");

        static string ShippedModel => TestData.PackageFile("Runtime/Models/temporalik-default.onnx");

        static string FixtureModel => ModelFixtures.PathOf(ModelFixtures.HeadAligned);

        [SetUp]
        public void SetUp()
        {
            m_Dir = Path.Combine(Path.GetTempPath(), "temporalik-predict-post-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Dir);
        }

        [TearDown]
        public void TearDown() => Directory.Delete(m_Dir, true);

        static int Run(params string[] args) => Program.BuildRoot().Parse(args).Invoke();

        static JsonElement Json(params string[] args)
        {
            var previous = Console.Out;
            var output = new StringWriter();
            Console.SetOut(output);
            try
            {
                Assert.That(Run(args), Is.EqualTo(0));
            }
            finally
            {
                Console.SetOut(previous);
            }
            return JsonDocument.Parse(output.ToString()).RootElement;
        }

        string Out(string name) => Path.Combine(m_Dir, name);

        [Test]
        public void PostNoneWritesWhatPredictWritesWithoutIt()
        {
            Assert.That(Run("predict", Walk, "-o", Out("plain.bvh"), "--model", FixtureModel), Is.EqualTo(0));
            Assert.That(Run("predict", Walk, "--post", "none", "-o", Out("none.bvh"), "--model", FixtureModel),
                Is.EqualTo(0));

            var plain = BvhReader.Read(Out("plain.bvh"));
            var none = BvhReader.Read(Out("none.bvh"));
            Assert.That(none.FrameCount, Is.EqualTo(plain.FrameCount));
            Assert.That(none.Joints.Select(j => j.Name), Is.EqualTo(plain.Joints.Select(j => j.Name)));
            Assert.That(none.Motion, Is.EqualTo(plain.Motion));
        }

        [Test]
        public void PostAllPinsHeadAndHandsToTheDevicesAndKeepsTheFeetAboveTheFloor()
        {
            var json = Json("predict", Walk, "--post", "all", "-o", Out("all.bvh"), "--model", ShippedModel,
                "--json");
            Assert.That(json.GetProperty("post").GetString(), Is.EqualTo("all"));

            var recording = TrackerRecording.Read(Walk);
            var motion = CanonicalMotionLoader.Load(Out("all.bvh"));
            Assert.That(motion.FrameCount, Is.EqualTo(json.GetProperty("frames").GetInt32()));
            Assert.That(motion.FrameRate, Is.EqualTo(50).Within(1e-6));
            var pose = new CanonicalPose(motion.Skeleton);
            double start = recording.Frames[0].Time;
            float worstDevice = 0, lowestFoot = float.PositiveInfinity;
            for (int f = 0; f < motion.FrameCount; f++)
            {
                pose.SetFromMotion(motion, f);
                var devices = DevicesAt(recording, start + f / motion.FrameRate);
                worstDevice = Math.Max(worstDevice, Math.Max(
                    Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.Head], devices.Head.Position),
                    Math.Max(Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.LeftHand],
                            devices.LeftHand.Position),
                        Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.RightHand],
                            devices.RightHand.Position))));
                foreach (int j in new[] { CanonicalSkeleton.LeftFoot, CanonicalSkeleton.LeftToeBase,
                    CanonicalSkeleton.RightFoot, CanonicalSkeleton.RightToeBase })
                    lowestFoot = Math.Min(lowestFoot, pose.GlobalPositions[j].Y);
            }
            Assert.That(worstDevice, Is.LessThan(0.01f), "metres from the head, left or right device");
            Assert.That(lowestFoot, Is.GreaterThan(-1e-5f), "metres above the floor (y = 0), to float rounding");
        }

        [Test]
        public void FootLockingCanBeSwitchedOffWithPostSet()
        {
            Assert.That(Run("predict", Walk, "--post", "ground", "-o", Out("locked.bvh"), "--model", ShippedModel),
                Is.EqualTo(0));
            var json = Json("predict", Walk, "--post", "ground", "--post-set", "FootLocking=false", "-o",
                Out("free.bvh"), "--model", ShippedModel, "--json");
            Assert.That(json.GetProperty("post").GetString(), Is.EqualTo("ground"));
            Assert.That(json.GetProperty("postSet")[0].GetString(), Is.EqualTo("FootLocking=false"));

            var locked = BvhReader.Read(Out("locked.bvh"));
            var free = BvhReader.Read(Out("free.bvh"));
            Assert.That(free.FrameCount, Is.EqualTo(locked.FrameCount));
            Assert.That(free.Motion, Is.Not.EqualTo(locked.Motion), "the locks moved the legs");
        }

        [Test]
        public void SeveralRecordingsArePostProcessedEachAsIfAlone()
        {
            var a = Out("a.csv");
            var b = Out("b.csv");
            new TrackerRecording(SyntheticTracking.Sampled(72, 2, jitter: 0.001, seed: 1)).Write(a);
            new TrackerRecording(SyntheticTracking.Sampled(90, 1.5, jitter: 0.001, seed: 2)).Write(b);
            var folder = Out("out");

            var json = Json("predict", a, b, "--post", "pin+ground", "-o", folder, "--model", FixtureModel, "--json");

            Assert.That(json.GetProperty("post").GetString(), Is.EqualTo("pin+ground"));
            Assert.That(json.GetProperty("recordings").GetArrayLength(), Is.EqualTo(2));
            foreach (var rec in new[] { a, b })
            {
                var alone = Out("alone-" + Path.GetFileNameWithoutExtension(rec) + ".bvh");
                Assert.That(Run("predict", rec, "--post", "pin+ground", "-o", alone, "--model", FixtureModel),
                    Is.EqualTo(0));
                var together = BvhReader.Read(Path.Combine(folder, Path.GetFileNameWithoutExtension(rec) + ".bvh"));
                Assert.That(together.Motion, Is.EqualTo(BvhReader.Read(alone).Motion), rec);
            }
        }

        [Test]
        public void AnUnknownConfigurationIsRefusedWithTheKnownOnes()
        {
            var errors = new StringWriter();
            Assert.That(Program.Run(new[] { "predict", Walk, "--post", "pin+walk", "-o", Out("x.bvh"), "--model",
                FixtureModel }, errors), Is.EqualTo(2));
            Assert.That(errors.ToString(), Does.StartWith("error: ").And.Contain("unknown stage 'walk'"));
            foreach (var known in new[] { "none", "smooth", "pin", "head", "hands", "ground", "seated", "all" })
                Assert.That(errors.ToString(), Does.Contain(known));
            Assert.That(File.Exists(Out("x.bvh")), Is.False);
        }

        [Test]
        public void PostSetWithAnUnknownFieldIsRefused()
        {
            var errors = new StringWriter();
            Assert.That(Program.Run(new[] { "predict", Walk, "--post", "all", "--post-set", "FootLock=false", "-o",
                Out("x.bvh"), "--model", FixtureModel }, errors), Is.EqualTo(2));
            Assert.That(errors.ToString(), Does.StartWith("error: ").And.Contain("'FootLock=false'")
                .And.Contain("PoseProcessorSettings"));
            Assert.That(File.Exists(Out("x.bvh")), Is.False);
        }

        [Test]
        public void SteppingWithNoStageIsTheSequentialPrediction()
        {
            var recording = TrackerRecording.Read(Walk);
            using var predictor = PosePredictor.Load(FixtureModel);
            predictor.Segmentation = SequenceSegmentation.Sequential;
            var offline = predictor.PredictRecording(recording);
            int reports = 0;
            var stepped = PostProcessedPrediction.Predict(predictor, recording.Frames, PoseProcessorSettings.None,
                new Progress(() => reports++));

            Assert.That(stepped.FrameCount, Is.EqualTo(offline.FrameCount));
            Assert.That(stepped.FrameRate, Is.EqualTo(offline.FrameRate));
            Assert.That(reports, Is.GreaterThan(1), "about once per second of motion");
            float worst = 0;
            for (int i = 0; i < offline.LocalRotations.Length; i++)
            {
                worst = Math.Max(worst, Vector3.Distance(stepped.LocalPositions[i], offline.LocalPositions[i]));
                worst = Math.Max(worst, 1 - Math.Abs(Quaternion.Dot(stepped.LocalRotations[i],
                    offline.LocalRotations[i])));
            }
            Assert.That(worst, Is.LessThan(1e-4f), "metres, and 1 - |q·q'| of the rotations");
        }

        [Test]
        public void ARecordingWhoseTimeGoesBackwardsIsRefusedNamingTheSample()
        {
            var frames = SyntheticTracking.Sampled(50, 1).ToList();
            var late = frames[7];
            late.Time = frames[3].Time;
            frames[7] = late;
            using var predictor = PosePredictor.Load(FixtureModel);
            Assert.That(() => PostProcessedPrediction.Predict(predictor, frames, PoseProcessorSettings.Default),
                Throws.ArgumentException.With.Message.Contains("sample 7"));
            Assert.That(() => PostProcessedPrediction.Predict(predictor, Array.Empty<TrackerFrame>(),
                PoseProcessorSettings.Default), Throws.ArgumentException.With.Message.Contains("no samples"));
        }

        // The recording's devices at a time: positions interpolated between the samples around it.
        static TrackerFrame DevicesAt(TrackerRecording recording, double time)
        {
            var frames = recording.Frames;
            int b = frames.FindIndex(s => s.Time >= time);
            if (b < 0) return frames[frames.Count - 1];
            if (b == 0) return frames[0];
            var before = frames[b - 1];
            var after = frames[b];
            float t = (float)((time - before.Time) / (after.Time - before.Time));
            return new TrackerFrame
            {
                Time = time,
                Head = new TrackerPose(Vector3.Lerp(before.Head.Position, after.Head.Position, t), after.Head.Rotation),
                LeftHand = new TrackerPose(Vector3.Lerp(before.LeftHand.Position, after.LeftHand.Position, t),
                    after.LeftHand.Rotation),
                RightHand = new TrackerPose(Vector3.Lerp(before.RightHand.Position, after.RightHand.Position, t),
                    after.RightHand.Rotation),
            };
        }

        sealed class Progress : IProgress<PredictionProgress>
        {
            readonly Action m_Report;

            public Progress(Action report) => m_Report = report;

            public void Report(PredictionProgress value)
            {
                Assert.That(value.TicksDone, Is.InRange(1, value.TickCount));
                m_Report();
            }
        }
    }
}
