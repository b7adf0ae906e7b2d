using System;
using System.IO;
using System.Linq;
using System.Numerics;
using System.Text.Json;
using NUnit.Framework;
using TemporalIK.Cli;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Tools.Alignment;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Tests.Tools
{
    /// <summary>
    /// <c>temporalik align</c> and <c>temporalik offsets</c> on files: a recording simulated from a procedural take
    /// (a known clock, offsets and tracking space), the aligned pair they write, and bad input named with what is
    /// wrong.
    /// </summary>
    public class AlignCommandTests
    {
        string m_Dir;

        [SetUp]
        public void SetUp()
        {
            m_Dir = Path.Combine(Path.GetTempPath(), "temporalik-align-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Dir);
        }

        [TearDown]
        public void TearDown() => Directory.Delete(m_Dir, true);

        static (int Code, string Out, string Error) Run(params string[] args)
        {
            var output = new StringWriter();
            var errors = new StringWriter();
            int code = Program.Run(args, output, errors);
            return (code, output.ToString(), errors.ToString());
        }

        internal static DeviceOffsets Planted => new DeviceOffsets
        {
            Head = new DeviceOffset(new Vector3(0.004f, 0.09f, 0.11f),
                Quaternion.CreateFromYawPitchRoll(0.03f, -0.25f, 0.02f)),
            LeftHand = new DeviceOffset(new Vector3(-0.07f, -0.02f, 0.03f),
                Quaternion.CreateFromYawPitchRoll(1.1f, 0.6f, -0.5f)),
            RightHand = new DeviceOffset(new Vector3(0.075f, -0.025f, 0.02f),
                Quaternion.CreateFromYawPitchRoll(-1.2f, 0.7f, 0.4f)),
        };

        // A 60 s procedural take and a 90 Hz recording of it that starts 3.25 s in, stamped from 500 s, drifting
        // 200 ppm, with the planted offsets, a turned and moved tracking space, and device noise.
        (string Recording, string Take, RecordingSimulation Simulation) Pair(Action<RecordingSimulation> edit = null)
        {
            var takePath = AlignmentTestTakes.WriteProcedural(Path.Combine(m_Dir, "take.bvh"), seconds: 60, seed: 4);
            var simulation = new RecordingSimulation
            {
                Rate = 90, Start = 3.25, ClockStart = 500, ClockPpm = 200, Offsets = Planted, SpaceYawDegrees = -65,
                SpaceMove = new Vector3(2.1f, 0, 0.4f), PositionNoise = 0.0015, RotationNoiseDegrees = 0.3,
            };
            edit?.Invoke(simulation);
            var recording = RecordingSimulator.Simulate(MocapTake.Load(takePath), simulation);
            var recordingPath = Path.Combine(m_Dir, "rec.csv");
            recording.Write(recordingPath);
            return (recordingPath, takePath, simulation);
        }

        [Test]
        public void AlignPrintsTheClockAndWritesTheAlignedTrimmedPair()
        {
            var (rec, take, s) = Pair();
            var outDir = Path.Combine(m_Dir, "aligned");

            var (code, output, errors) = Run("align", rec, take, "-o", outDir, "--json");

            Assert.That(code, Is.EqualTo(0), errors);
            var json = JsonDocument.Parse(output).RootElement;
            Assert.That(json.GetProperty("offset").GetDouble(), Is.EqualTo(s.Start - s.ClockStart).Within(0.002));
            Assert.That(json.GetProperty("recordingClockPpm").GetDouble(), Is.EqualTo(200).Within(20));
            Assert.That(json.GetProperty("drops").GetArrayLength(), Is.EqualTo(0));
            var frames = json.GetProperty("frames");
            int first = frames[0].GetInt32(), last = frames[1].GetInt32();
            Assert.That(first, Is.EqualTo((int)Math.Ceiling(3.25 * 120)));

            var aligned = TrackerRecording.Read(Path.Combine(outDir, "rec.csv"));
            var cut = MocapTake.Load(Path.Combine(outDir, "take.bvh"));
            Assert.That(aligned.Count, Is.EqualTo(last - first + 1));
            Assert.That(cut.FrameCount, Is.EqualTo(last - first + 1));
            Assert.That(aligned.Frames[1].Time, Is.EqualTo(1 / cut.FrameRate).Within(1e-9));
            Assert.That(aligned.Header.DisplayRate, Is.EqualTo(cut.FrameRate));
            Assert.That(File.Exists(Path.Combine(outDir, "alignment.json")), Is.True);

            // Sample k is the devices at the cut take's frame k: the planted offset on the joint, in the tracking
            // space, to within the noise and the interpolation between 90 Hz samples.
            var space = Quaternion.CreateFromAxisAngle(Vector3.UnitY, (float)(s.SpaceYawDegrees * Math.PI / 180));
            double worst = 0;
            for (int k = 0; k < cut.FrameCount; k += 7)
            {
                var joint = Planted.LeftHand.Apply(cut.JointPosition(TrackerDevice.LeftHand, k),
                    cut.JointRotation(TrackerDevice.LeftHand, k));
                var expected = Vector3.Transform(joint.Position, space) + s.SpaceMove;
                worst = Math.Max(worst, Vector3.Distance(expected, aligned.Frames[k].LeftHand.Position));
            }
            Assert.That(worst * 1000, Is.LessThan(12), "mm, the worst left-hand sample");
        }

        [Test]
        public void AlignPrintsTablesOfChunksAndSteps()
        {
            var (rec, take, _) = Pair(s => s.Drops.Add((30.2, 1.0)));

            var (code, output, errors) = Run("align", rec, take, "-o", Path.Combine(m_Dir, "aligned"));

            Assert.That(code, Is.EqualTo(0), errors);
            Assert.That(output, Does.Contain("| offset").And.Contain("ppm").And.Contain("Chunks")
                .And.Contain("Dropped stretches").And.Contain("+1.00"));
        }

        [Test]
        public void OffsetsRecoversThePlantedOffsetsAndWritesFilesTheRuntimeAndUnityLoad()
        {
            var (rec, take, _) = Pair();
            var offsetsPath = Path.Combine(m_Dir, "offsets.json");
            var profilePath = Path.Combine(m_Dir, "Me.asset");

            var (code, output, errors) = Run("offsets", rec, take, "-o", offsetsPath, "--profile", profilePath,
                "--json");

            Assert.That(code, Is.EqualTo(0), errors);
            var solved = DeviceOffsets.ReadFile(offsetsPath);
            for (int d = 0; d < 3; d++)
            {
                var device = (TrackerDevice)d;
                double mm = Vector3.Distance(solved[device].Position, Planted[device].Position) * 1000;
                double degrees = Features.CanonicalTestMotion.Angle(solved[device].Rotation,
                    Planted[device].Rotation) * 180 / Math.PI;
                TestContext.Out.WriteLine($"{device}: {mm:0.000} mm, {degrees:0.000} degrees from the planted offset");
                Assert.That(mm, Is.LessThan(2), $"{device} mm");
                Assert.That(degrees, Is.LessThan(1), $"{device} degrees");
            }
            var json = JsonDocument.Parse(output).RootElement;
            Assert.That(json.GetProperty("space").GetProperty("yawDegrees").GetDouble(), Is.EqualTo(-65).Within(0.2));
            Assert.That(json.GetProperty("devices").GetProperty("head").GetProperty("rmsMm").GetDouble(),
                Is.LessThan(5));

            var asset = File.ReadAllText(profilePath);
            Assert.That(asset, Does.Contain("m_Name: Me\n").And.Contain("m_BodySize: ").And.Contain("m_HeadRotation"));
            var meta = File.ReadAllText(TestData.PackageFile("Runtime/Unity/CalibrationProfile.cs.meta"));
            Assert.That(meta, Does.Contain("guid: " + CalibrationProfileAsset.ScriptGuid),
                "the asset names the CalibrationProfile script by its GUID");
        }

        [Test]
        public void OffsetsOnTheAlignedPairAgreeWithOffsetsOnTheRawOne()
        {
            var (rec, take, _) = Pair();
            var outDir = Path.Combine(m_Dir, "aligned");
            Assert.That(Run("align", rec, take, "-o", outDir).Code, Is.EqualTo(0));

            var (code, _, errors) = Run("offsets", Path.Combine(outDir, "rec.csv"), Path.Combine(outDir, "take.bvh"),
                "--aligned", "-o", Path.Combine(m_Dir, "offsets.json"));

            Assert.That(code, Is.EqualTo(0), errors);
            var solved = DeviceOffsets.ReadFile(Path.Combine(m_Dir, "offsets.json"));
            for (int d = 0; d < 3; d++)
                Assert.That(Vector3.Distance(solved[(TrackerDevice)d].Position, Planted[(TrackerDevice)d].Position),
                    Is.LessThan(0.002));
        }

        [Test]
        public void OffsetsRewriteMovesTheAlignedRecordingIntoTheTakesSpaceWithTheSolvedCalibration()
        {
            var (rec, take, _) = Pair();
            var aligned = Path.Combine(m_Dir, "aligned");
            Assert.That(Run("align", rec, take, "-o", aligned).Code, Is.EqualTo(0));
            var alignedRec = Path.Combine(aligned, "rec.csv");
            var alignedTake = Path.Combine(aligned, "take.bvh");

            var (code, output, errors) = Run("offsets", alignedRec, alignedTake, "--aligned", "-o",
                Path.Combine(m_Dir, "offsets.json"), "--rewrite", alignedRec);

            Assert.That(code, Is.EqualTo(0), errors);
            Assert.That(output, Does.Contain("the solved offsets"));
            var moved = TrackerRecording.Read(alignedRec);
            var cut = MocapTake.Load(alignedTake);
            Assert.That(moved.Header.Calibration, Is.Not.Null);
            double worst = 0;
            for (int k = 0; k < cut.FrameCount; k += 5)
            {
                var expected = Planted.RightHand.Apply(cut.JointPosition(TrackerDevice.RightHand, k),
                    cut.JointRotation(TrackerDevice.RightHand, k));
                worst = Math.Max(worst, Vector3.Distance(expected.Position, moved.Frames[k].RightHand.Position));
            }
            Assert.That(worst * 1000, Is.LessThan(12), "mm: the devices on their joints in the take's space");
        }

        [Test]
        public void DatasetBuildTakesTheFolderAlignWroteAsAPair()
        {
            var (rec, take, _) = Pair();
            var aligned = Path.Combine(m_Dir, "aligned");
            Assert.That(Run("align", rec, take, "-o", aligned).Code, Is.EqualTo(0));
            var data = Path.Combine(m_Dir, "data");

            var (code, output, errors) = Run("dataset", "build", "--pair", aligned, "-o", data, "--json");

            Assert.That(code, Is.EqualTo(0), errors + output);
            var description = Core.Serialization.JsonValue.ReadFile(Path.Combine(data, "dataset.json"));
            var source = description["sources"].Items.Single();
            Assert.That(source["source"].AsString(), Is.EqualTo("aligned/rec.csv=take.bvh"));
            Assert.That(description["trackers"]["synthesis"].AsString(), Does.Contain("aligned pairs"));
        }

        [Test]
        public void DatasetBuildWantsInputsOrPairs()
        {
            // dataset build reports its own option errors on the process's error stream.
            var previous = Console.Error;
            var errors = new StringWriter();
            Console.SetError(errors);
            try
            {
                var (code, _, _) = Run("dataset", "build", "-o", Path.Combine(m_Dir, "data"));

                Assert.That(code, Is.EqualTo(2));
                Assert.That(errors.ToString(), Does.Contain("--pair"));
            }
            finally
            {
                Console.SetError(previous);
            }
        }

        [Test]
        public void OffsetsRefusesAPairThatIsNotAligned()
        {
            var (rec, take, _) = Pair();

            var (code, _, errors) = Run("offsets", rec, take, "--aligned", "-o", Path.Combine(m_Dir, "o.json"));

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("rec.csv").And.Contain("not an aligned pair"));
        }

        [Test]
        public void AMissingRecordingIsNamed()
        {
            var take = AlignmentTestTakes.WriteProcedural(Path.Combine(m_Dir, "take.bvh"), seconds: 5);

            var (code, _, errors) = Run("align", Path.Combine(m_Dir, "nothing.csv"), take);

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("nothing.csv").And.Contain("no such tracker recording"));
        }

        [Test]
        public void AMissingTakeIsNamed()
        {
            var (rec, _, _) = Pair();

            var (code, _, errors) = Run("align", rec, Path.Combine(m_Dir, "nothing.bvh"));

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("nothing.bvh").And.Contain("no such mocap take"));
        }

        [Test]
        public void ARecordingThatDoesNotMoveIsRefusedAsFlat()
        {
            var take = AlignmentTestTakes.WriteProcedural(Path.Combine(m_Dir, "take.bvh"), seconds: 20);
            var still = new TrackerRecording(Enumerable.Range(0, 900).Select(i => new TrackerFrame
            {
                Time = i / 90.0,
                Head = new TrackerPose(new Vector3(0, 1.6f, 0), Quaternion.Identity),
                LeftHand = new TrackerPose(new Vector3(-0.3f, 1.1f, 0.2f), Quaternion.Identity),
                RightHand = new TrackerPose(new Vector3(0.3f, 1.1f, 0.2f), Quaternion.Identity),
            }));
            var rec = Path.Combine(m_Dir, "still.csv");
            still.Write(rec);

            var (code, _, errors) = Run("align", rec, take, "-o", Path.Combine(m_Dir, "out"));

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("still.csv").And.Contain("hardly change"));
        }

        [Test]
        public void ARecordingOfOtherMotionIsRefusedAsUncorrelated()
        {
            var take = AlignmentTestTakes.WriteProcedural(Path.Combine(m_Dir, "take.bvh"), seconds: 30, seed: 1);
            var other = MocapTake.FromDocument(AlignmentTestTakes.ProceduralDocument(30, 120, seed: 9));
            var rec = Path.Combine(m_Dir, "other.csv");
            RecordingSimulator.Simulate(other, new RecordingSimulation { Rate = 90 }).Write(rec);

            var (code, _, errors) = Run("align", rec, take, "-o", Path.Combine(m_Dir, "out"), "--min-peak", "0.9");

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("other.csv").And.Contain("does not correlate"));
        }

        [Test]
        public void ARecordingStartedOutsideTheLagWindowDoesNotCorrelate_AndTheMessageSaysWhatToGive()
        {
            var (rec, take, _) = Pair(s =>
            {
                s.Start = 40;
                s.Duration = 15;
            });

            var (code, _, errors) = Run("align", rec, take, "-o", Path.Combine(m_Dir, "out"), "--max-lag", "5");

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors,
                Does.Contain("rec.csv").And.Contain("does not correlate").And.Contain("--expected-start"));
            Assert.That(Run("align", rec, take, "-o", Path.Combine(m_Dir, "out"), "--max-lag", "5",
                "--expected-start", "38").Code, Is.EqualTo(0), "found once told where to look");
        }

        [Test]
        public void ARecordingExpectedBeyondTheTakeIsRefusedAsNotOverlapping()
        {
            var (rec, take, _) = Pair();

            var (code, _, errors) = Run("align", rec, take, "--expected-start", "300", "--max-lag", "5");

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("rec.csv").And.Contain("take.bvh").And.Contain("overlap by less than"));
        }

        [Test]
        public void ARecordingTooShortIsRefused()
        {
            var (rec, take, _) = Pair(s => s.Duration = 0.5);

            var (code, _, errors) = Run("align", rec, take);

            Assert.That(code, Is.EqualTo(2));
            Assert.That(errors, Does.Contain("rec.csv").And.Contain("at least 1 s"));
        }
    }
}
