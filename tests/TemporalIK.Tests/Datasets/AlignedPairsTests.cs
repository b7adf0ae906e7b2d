using System;
using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Features;
using TemporalIK.Tests.Tools.Alignment;
using TemporalIK.Tools.Alignment;
using TemporalIK.Tools.Datasets;

namespace TemporalIK.Tests.Datasets
{
    /// <summary>
    /// <c>dataset build --pair</c>: inputs from an aligned recording instead of forward kinematics. A recording that is
    /// exactly the FK devices gives the FK build; recorded offsets come off as the runtime takes them off; lost
    /// tracking goes through the runtime's guard; a pair that is not aligned is named and skipped.
    /// </summary>
    public class AlignedPairsTests
    {
        string m_Work;

        [SetUp]
        public void CreateWork()
        {
            m_Work = Path.Combine(Path.GetTempPath(), "temporalik-pairs-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Work);
        }

        [TearDown]
        public void RemoveWork()
        {
            if (Directory.Exists(m_Work)) Directory.Delete(m_Work, true);
        }

        // A procedural take at the model's rate (so no resampling stands between the two builds).
        string Take() => AlignmentTestTakes.WriteProcedural(Path.Combine(m_Work, "take.bvh"), seconds: 12,
            frameRate: 50, seed: 2);

        // The FK devices of the take as the builder computes them, one sample per frame from 0, placed by offsets.
        static TrackerRecording FkRecording(string take, DeviceOffsets offsets = null)
        {
            var motion = MocapTake.Load(take).Motion;
            var synthesizer = new TrackerSynthesizer(offsets);
            var pose = new CanonicalPose(motion.Skeleton);
            var recording = new TrackerRecording();
            for (int f = 0; f < motion.FrameCount; f++)
            {
                pose.SetFromMotion(motion, f);
                recording.Frames.Add(synthesizer.FromCanonicalPose(f / motion.FrameRate, pose.GlobalPositions,
                    pose.GlobalRotations));
            }
            return recording;
        }

        DatasetBuilder.Result Build(string output, string[] inputs, params RecordingPair[] pairs)
        {
            var result = new DatasetBuilder(new DatasetOptions
            {
                Inputs = inputs, Pairs = pairs, Output = Path.Combine(m_Work, output), Jobs = 1,
            }).Build();
            Assert.That(result.Issues.Where(i => i.Kind == DatasetIssue.BelowFloor), Is.Empty,
                "no lifting, which the FK build does and the pair does not");
            return result;
        }

        float[] Read(string output, string file) => NpyWriter.Read(Path.Combine(m_Work, output, file), out _, out _);

        [Test]
        public void APairWhoseRecordingIsExactlyTheFkDevicesEqualsTheFkBuild()
        {
            var take = Take();
            var rec = Path.Combine(m_Work, "rec.csv");
            FkRecording(take).Write(rec);

            var fk = Build("fk", new[] { take });
            var paired = Build("pair", Array.Empty<string>(), new RecordingPair(rec, take));

            Assert.That(paired.Written && fk.Written, Is.True);
            Assert.That(paired.Rows, Is.EqualTo(fk.Rows));
            // Targets are in the frame of the head the inputs give, so they share the CSV's rounding.
            Assert.That(CanonicalTestMotion.MaxDifference(Read("pair", "y.npy"), Read("fk", "y.npy")),
                Is.LessThan(1e-4f), "targets: the same take");
            Assert.That(CanonicalTestMotion.MaxDifference(Read("pair", "x.npy"), Read("fk", "x.npy")),
                Is.LessThan(1e-4f), "inputs: the same devices, read back from the CSV (velocities scale its rounding)");
            Assert.That(paired.Files.Single().Sequences.Single().Source, Is.EqualTo(
                Path.GetFileName(m_Work) + "/rec.csv=take.bvh"));
        }

        [Test]
        public void TheHeadersCalibrationOffsetsComeOffAsAtRunTime()
        {
            var take = Take();
            var offsets = new DeviceOffsets
            {
                Head = new DeviceOffset(new Vector3(0, 0.09f, 0.11f),
                    Quaternion.CreateFromYawPitchRoll(0, -0.3f, 0)),
                LeftHand = new DeviceOffset(new Vector3(-0.07f, 0, 0.02f),
                    Quaternion.CreateFromYawPitchRoll(1, 0.5f, 0)),
                RightHand = new DeviceOffset(new Vector3(0.07f, 0, 0.02f),
                    Quaternion.CreateFromYawPitchRoll(-1, 0.5f, 0)),
            };
            var recording = FkRecording(take, offsets);
            float bodySize = BodySize.FromRestPose(MocapTake.Load(take).Motion.Skeleton);
            recording.Header = new TrackerRecordingHeader
            {
                Calibration = new RecordedCalibration(bodySize, 0, offsets),
            };
            var rec = Path.Combine(m_Work, "rec.csv");
            recording.Write(rec);

            Build("fk", new[] { take });
            Build("pair", Array.Empty<string>(), new RecordingPair(rec, take));

            var pair = Read("pair", "x.npy");
            var fk = Read("fk", "x.npy");
            Assert.That(CanonicalTestMotion.MaxDifference(DeviceColumns(pair), DeviceColumns(fk)),
                Is.LessThan(1e-4f), "devices with their offsets taken off are the joints");
            // The calibration measured no arm span and no hip height: the network is fed the typical body's, as at run
            // time, while the FK build tells it the take's own.
            Assert.That(pair[35], Is.EqualTo(HeadAlignedFeatureSet.TypicalProportions.ArmSpan));
            Assert.That(pair[36], Is.EqualTo(HeadAlignedFeatureSet.TypicalProportions.HipHeight));
            Assert.That(fk[35], Is.GreaterThan(0.5f));
        }

        // The columns of each row that come from the devices (all but the two proportions at the end).
        static float[] DeviceColumns(float[] x)
        {
            const int width = 37, devices = 35;
            var result = new float[x.Length / width * devices];
            for (int r = 0; r < x.Length / width; r++) Array.Copy(x, r * width, result, r * devices, devices);
            return result;
        }

        [Test]
        public void LostTrackingGoesThroughTheRuntimesGuard()
        {
            var take = Take();
            var recording = FkRecording(take);
            for (int f = 200; f < 260; f++)
            {
                var frame = recording.Frames[f];
                frame.LeftHand = new TrackerPose(new Vector3(float.NaN), Quaternion.Identity, false);
                recording.Frames[f] = frame;
            }
            var rec = Path.Combine(m_Work, "rec.csv");
            recording.Write(rec);

            Build("pair", Array.Empty<string>(), new RecordingPair(rec, take));

            // What the runtime feeds the model from these samples: each through the guard, then encoded.
            var motion = MocapTake.Load(take).Motion;
            var set = FeatureSetFactory.Create(FeatureSetFactory.DefaultName);
            set.Reset();
            set.BodySize = BodySize.FromRestPose(motion.Skeleton);
            set.Proportions = BodyProportions.FromRestPose(motion.Skeleton);
            var guard = new TrackerInputGuard(set.BodySize);
            var expected = new float[recording.Count * set.InputSize];
            var read = TrackerRecording.Read(rec);
            for (int f = 0; f < read.Count; f++)
            {
                guard.Apply(read.Frames[f], out var clean, out _);
                set.EncodeInput(clean, expected.AsSpan(f * set.InputSize, set.InputSize));
            }
            var inputs = Read("pair", "x.npy");
            Assert.That(inputs.All(float.IsFinite), Is.True, "no NaN reaches the inputs");
            Assert.That(CanonicalTestMotion.MaxDifference(inputs, expected), Is.LessThan(1e-6f));
        }

        [Test]
        public void APairThatIsNotAlignedIsNamedAndSkipped()
        {
            var take = Take();
            var recording = FkRecording(take);
            recording.Frames.RemoveRange(0, 100);
            var rec = Path.Combine(m_Work, "rec.csv");
            recording.Write(rec);

            var result = new DatasetBuilder(new DatasetOptions
            {
                Pairs = new[] { new RecordingPair(rec, take) }, Output = Path.Combine(m_Work, "out"),
            }).Build();

            Assert.That(result.Written, Is.False);
            var issue = result.Issues.Single(i => i.Kind == DatasetIssue.Rejected);
            Assert.That(issue.Message, Does.Contain("rec.csv").And.Contain("not an aligned pair")
                .And.Contain("temporalik align"));
        }

        [Test]
        public void PairsAreGivenAsRecEqualsTakeOrAsTheFolderAlignWrote()
        {
            var pair = RecordingPair.Parse("a/b=c/rec.csv=d/take.bvh");
            Assert.That(pair.Recording, Is.EqualTo("a/b=c/rec.csv"));
            Assert.That(pair.Take, Is.EqualTo("d/take.bvh"));
            Assert.That(() => RecordingPair.Parse("rec.csv"),
                Throws.ArgumentException.With.Message.Contains("RECORDING.csv=TAKE.bvh"));
            Assert.That(() => RecordingPair.Parse(m_Work),
                Throws.ArgumentException.With.Message.Contains("alignment.json"));

            File.WriteAllText(Path.Combine(m_Work, "alignment.json"),
                "{ \"outputs\": { \"recording\": \"rec.csv\", \"take\": \"take.bvh\" } }");
            var folder = RecordingPair.Parse(m_Work);
            Assert.That(folder.Recording, Is.EqualTo(Path.Combine(m_Work, "rec.csv")));
            Assert.That(folder.Take, Is.EqualTo(Path.Combine(m_Work, "take.bvh")));
        }
    }
}
