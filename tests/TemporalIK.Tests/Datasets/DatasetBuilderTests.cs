using System;
using System.Globalization;
using System.IO;
using System.Linq;
using NUnit.Framework;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Serialization;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Features;
using TemporalIK.Tools.Datasets;

namespace TemporalIK.Tests.Datasets
{
    /// <summary>
    /// <c>temporalik dataset build</c> on two short cmu-val takes (and edited copies of them): the arrays agree with
    /// dataset.json, sequences tile the rows, augmentation and repairs are applied and reported, bad files are named.
    /// </summary>
    public class DatasetBuilderTests
    {
        static readonly string[] s_Takes = { "08_05.bvh", "02_02.bvh" };
        string m_Work;

        [SetUp]
        public void CreateWork()
        {
            m_Work = Path.Combine(Path.GetTempPath(), "temporalik-dataset-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Work);
        }

        [TearDown]
        public void RemoveWork()
        {
            if (Directory.Exists(m_Work)) Directory.Delete(m_Work, true);
        }

        [Test]
        public void TheArraysHaveTheShapesDatasetJsonStates_AndSequencesTileTheRows()
        {
            var input = CopyTakes("cmu-val");
            var result = Build(new DatasetOptions { Inputs = new[] { input }, Mirror = true, YawCopies = 1, Jobs = 2 });
            Assert.That(result.Written, Is.True);

            var json = JsonValue.ReadFile(Path.Combine(m_Work, "out", "dataset.json"));
            var x = NpyWriter.Read(Path.Combine(m_Work, "out", json["files"]["x"].AsString()), out long xRows,
                out int xCols);
            var y = NpyWriter.Read(Path.Combine(m_Work, "out", json["files"]["y"].AsString()), out long yRows,
                out int yCols);
            Assert.That(json["formatVersion"].AsInt(), Is.EqualTo(1));
            Assert.That(json["frameRate"].AsDouble(), Is.EqualTo(50.0));
            Assert.That(xCols, Is.EqualTo(json["inputSize"].AsInt()).And.EqualTo(37));
            Assert.That(yCols, Is.EqualTo(json["outputSize"].AsInt()).And.EqualTo(133));
            Assert.That(xRows, Is.EqualTo(yRows).And.EqualTo((long)json["frames"].AsDouble()));
            Assert.That(x.All(float.IsFinite) && y.All(float.IsFinite), Is.True, "no NaN or infinity in the arrays");

            long next = 0;
            foreach (var s in json["sequences"].Items)
            {
                Assert.That((long)s["start"].AsDouble(), Is.EqualTo(next), "sequences are contiguous, in row order");
                Assert.That(s["length"].AsInt(), Is.GreaterThanOrEqualTo(32));
                next += s["length"].AsInt();
            }
            Assert.That(next, Is.EqualTo(xRows), "sequence lengths sum to the rows");
            // Two takes x (original + 1 yaw copy) x (plain + mirrored).
            Assert.That(json["sequences"].Count, Is.EqualTo(8));
            Assert.That(json["sequences"].Items.Count(s => s["mirrored"].AsBool()), Is.EqualTo(4));
            Assert.That(json["sources"].Items.Select(s => s["source"].AsString()),
                Is.EquivalentTo(s_Takes.Select(t => "cmu-val/" + t)));
            Assert.That(json["sources"].Items.All(s => s["rig"].AsString() == "cmu"), Is.True);
            Assert.That(FeatureSetFactory.Create(json["features"]).Name, Is.EqualTo("head-aligned"));
            ReferenceSkeleton.FromJson(json["skeleton"], out float bodySize);
            Assert.That(bodySize, Is.InRange(1.2f, 1.8f));
        }

        [Test]
        public void TheOutputDependsOnTheSeed_NotOnTheSchedule()
        {
            var input = CopyTakes("cmu-val");
            Build(new DatasetOptions { Inputs = new[] { input }, YawCopies = 1, Jobs = 1 }, "a");
            Build(new DatasetOptions { Inputs = new[] { input }, YawCopies = 1, Jobs = 2 }, "b");
            Build(new DatasetOptions { Inputs = new[] { input }, YawCopies = 1, Jobs = 2, Seed = 9 }, "c");
            var a = File.ReadAllBytes(Path.Combine(m_Work, "a", "y.npy"));
            Assert.That(File.ReadAllBytes(Path.Combine(m_Work, "b", "y.npy")), Is.EqualTo(a));
            Assert.That(File.ReadAllBytes(Path.Combine(m_Work, "c", "y.npy")), Is.Not.EqualTo(a));
        }

        [Test]
        public void MirroringTwice_GivesTheSameEncodedArrays_AndOnceSwapsTheHands()
        {
            var path = Path.Combine(TestData.RequireData("cmu-val"), s_Takes[0]);
            var motion = MotionEdits.Slice(CanonicalMotionLoader.Load(BvhReader.Read(path), out _), 0, 200);
            Encode(motion, out var x, out var y);
            Encode(MotionEdits.Mirror(MotionEdits.Mirror(motion)), out var x2, out var y2);
            Assert.That(x2, Is.EqualTo(x));
            Assert.That(y2, Is.EqualTo(y));

            Encode(MotionEdits.Mirror(motion), out var xm, out _);
            var set = new HeadAlignedFeatureSet();
            int left = set.Inputs.First(f => f.Name == "leftHand.position").Offset;
            int right = set.Inputs.First(f => f.Name == "rightHand.position").Offset;
            for (int f = 0; f < 200; f++)
            {
                Assert.That(xm[f * 37 + left], Is.EqualTo(-x[f * 37 + right]).Within(1e-4f),
                    "mirrored left hand x = -right hand x");
                Assert.That(xm[f * 37 + left + 1], Is.EqualTo(x[f * 37 + right + 1]).Within(1e-4f), "heights agree");
            }
        }

        [Test]
        public void YawCopiesOfHeadAlignedFeatures_DifferOnlyByTheirBodies()
        {
            var path = Path.Combine(TestData.RequireData("cmu-val"), s_Takes[0]);
            var motion = MotionEdits.Slice(CanonicalMotionLoader.Load(BvhReader.Read(path), out _), 0, 100);
            var ones = Enumerable.Repeat(1f, 21).ToArray();
            Encode(motion, out var x, out var y);
            Encode(MotionEdits.Reshape(motion, 2.2f, 1.13f, ones), out var xt, out var yt);
            Assert.That(CanonicalTestMotion.MaxDifference(x, xt), Is.LessThan(1e-4f),
                "turned and uniformly scaled: same inputs");
            Assert.That(CanonicalTestMotion.MaxDifference(y, yt), Is.LessThan(1e-4f),
                "turned and uniformly scaled: same targets");
            var bones = ones.Select((_, j) => j == 14 || j == 18 ? 1.05f : 1f).ToArray();
            Encode(MotionEdits.Reshape(motion, 0, 1, bones), out var xb, out _);
            Assert.That(CanonicalTestMotion.MaxDifference(x, xb), Is.GreaterThan(1e-3f),
                "longer shins change the inputs");
        }

        [Test]
        public void ABrokenFile_IsNamedAndSkipped_UnlessStrict()
        {
            var input = CopyTakes("cmu-val", 1);
            File.WriteAllText(Path.Combine(input, "broken.bvh"), "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n");
            var result = Build(new DatasetOptions { Inputs = new[] { input } });
            Assert.That(result.Written, Is.True, "the good file is still written");
            Assert.That(result.RejectedFiles, Is.EqualTo(1));
            var issue = result.Issues.Single(i => i.Kind == DatasetIssue.Rejected);
            Assert.That(issue.Source, Is.EqualTo("cmu-val/broken.bvh"));
            Assert.That(issue.Message, Does.Contain("broken.bvh"));
            var json = JsonValue.ReadFile(Path.Combine(m_Work, "out", "dataset.json"));
            Assert.That(
                json["issues"].Items.Any(i => i["source"].AsString() == "cmu-val/broken.bvh"
                    && i["kind"].AsString() == "rejected"), Is.True);

            var strict = Build(new DatasetOptions { Inputs = new[] { input }, Strict = true }, "strict");
            Assert.That(strict.Written, Is.False);
            Assert.That(Directory.Exists(Path.Combine(m_Work, "strict")), Is.False);
        }

        [Test]
        public void ARootJumpThatStays_SplitsTheTakeThere_AndIsReportedWithItsFrame()
        {
            var input = CopyTakes("cmu-val", 1, (frame, values) =>
            {
                // From file frame 150 on, the root sits 20 units (1.1 m) further along x.
                if (frame >= 150)
                    values[0] = (double.Parse(values[0], CultureInfo.InvariantCulture) + 20)
                        .ToString("R", CultureInfo.InvariantCulture);
            });
            var result = Build(new DatasetOptions { Inputs = new[] { input } });
            var jump = result.Issues.Single(i => i.Kind == DatasetIssue.RootJump);
            Assert.That(jump.Frame, Is.EqualTo(150));
            Assert.That(jump.Action, Does.Contain("split"));
            var sequences = result.Files[0].Sequences;
            Assert.That(sequences.Count, Is.EqualTo(2));
            Assert.That(sequences[0].SourceEnd, Is.EqualTo(150));
            Assert.That(sequences[1].SourceStart, Is.EqualTo(150));
        }

        [Test]
        public void ARootSpike_IsInterpolatedAway()
        {
            var input = CopyTakes("cmu-val", 1, (frame, values) =>
            {
                if (frame >= 100 && frame < 103)
                    values[1] = (double.Parse(values[1], CultureInfo.InvariantCulture) + 8)
                        .ToString("R", CultureInfo.InvariantCulture);
            });
            var result = Build(new DatasetOptions { Inputs = new[] { input } });
            var jump = result.Issues.Single(i => i.Kind == DatasetIssue.RootJump);
            Assert.That(jump.Frame, Is.EqualTo(100));
            Assert.That(jump.Action, Is.EqualTo("interpolated the pose over frames 100-102"));
            Assert.That(result.Files[0].Sequences.Count, Is.EqualTo(1));
        }

        [Test]
        public void FeetBelowTheFloor_LiftTheTake_AndAreReported()
        {
            var input = CopyTakes("cmu-val", 1, (frame, values) =>
                values[1] = (double.Parse(values[1], CultureInfo.InvariantCulture) - 2)
                .ToString("R", CultureInfo.InvariantCulture)); // 11 cm down
            var result = Build(new DatasetOptions { Inputs = new[] { input } });
            var issue = result.Issues.Single(i => i.Kind == DatasetIssue.BelowFloor);
            Assert.That(issue.Message, Does.Match(@"the feet go 1[0-9]\.[0-9] cm below the floor"));
            Assert.That(issue.Action, Does.StartWith("lifted the take"));
        }

        [Test]
        public void SpeedCopies_PlayTheTakeFasterOrSlower_InProportionallyFewerOrMoreTicks()
        {
            var input = CopyTakes("cmu-val", count: 1);
            Build(
                new DatasetOptions
                { Inputs = new[] { input }, YawCopies = 4, SpeedMin = 0.8f, SpeedMax = 1.25f, Jobs = 1 });
            var sequences = JsonValue.ReadFile(Path.Combine(m_Work, "out", "dataset.json"))["sequences"].Items.ToList();
            Assert.That(sequences.Count, Is.EqualTo(5));
            Assert.That(sequences[0]["speed"].AsDouble(), Is.EqualTo(1.0), "copy 0 is the take itself");
            int ticks = sequences[0]["length"].AsInt();
            foreach (var copy in sequences.Skip(1))
            {
                double speed = copy["speed"].AsDouble();
                Assert.That(speed, Is.InRange(0.8, 1.25));
                Assert.That(copy["length"].AsInt(), Is.EqualTo((ticks - 1) / speed + 1).Within(1.01),
                    $"ticks at speed {speed:0.###}");
            }
            Assert.That(sequences.Skip(1).Select(c => c["speed"].AsDouble()).Distinct().Count(), Is.EqualTo(4),
                "each copy draws its own speed");
        }

        [Test]
        public void WithoutASpeedRange_CopiesKeepTheirSpeed_AndTheirRandomDraws()
        {
            var input = CopyTakes("cmu-val", count: 1);
            Build(new DatasetOptions { Inputs = new[] { input }, YawCopies = 2, Jobs = 1 }, "a");
            Build(
                new DatasetOptions
                { Inputs = new[] { input }, YawCopies = 2, SpeedMin = 1, SpeedMax = 1, Jobs = 1 }, "b");
            Assert.That(File.ReadAllBytes(Path.Combine(m_Work, "b", "y.npy")),
                Is.EqualTo(File.ReadAllBytes(Path.Combine(m_Work, "a", "y.npy"))));
            var sequences = JsonValue.ReadFile(Path.Combine(m_Work, "a", "dataset.json"))["sequences"].Items;
            Assert.That(sequences.All(s => s["speed"].AsDouble() == 1), Is.True);
            Assert.That(() => new DatasetBuilder(new DatasetOptions { SpeedMin = 0, SpeedMax = 1 }),
                Throws.ArgumentException.With.Message.Contains("speed range"));
        }

        [Test]
        public void AHeadAlignedDataSet_CarriesAPositionMapThatGivesTheTakesJointPositions_AndAPaperOneNone()
        {
            var input = CopyTakes("cmu-val", count: 1);
            Build(new DatasetOptions { Inputs = new[] { input }, Jobs = 1 }, "head");
            Build(new DatasetOptions { Inputs = new[] { input }, Jobs = 1, Features = "paper" }, "paper");
            var json = JsonValue.ReadFile(Path.Combine(m_Work, "head", "dataset.json"));
            var map = json["positionMap"];
            Assert.That(map["shape"].Items.Select(v => v.AsInt()), Is.EqualTo(new[] { 63, 196 }));
            var rows = map["rows"].Items.Select(v => v.AsInt()).ToArray();
            var columns = map["columns"].Items.Select(v => v.AsInt()).ToArray();
            var values = map["values"].Items.Select(v => (float)v.AsDouble()).ToArray();
            var y = NpyWriter.Read(Path.Combine(m_Work, "head", "y.npy"), out long frames, out _);
            float bodySize = (float)json["sequences"][0]["bodySize"].AsDouble();

            // One take: the reference skeleton is the take's own, so map . extended target (in body sizes, times the
            // take's body size) is each joint's position in the heading frame.
            var motion =
                Core.Kinematics.MotionResampler.Resample(
                    CanonicalMotionLoader.Load(Path.Combine(input, s_Takes[0])), 50);
            var set = new HeadAlignedFeatureSet { BodySize = bodySize };
            var synthesizer = new TrackerSynthesizer();
            var pose = new CanonicalPose(motion.Skeleton);
            var x = new float[set.InputSize];
            double sum = 0;
            var extended = new float[OutputPositionMap.ExtendedSize(set)];
            for (int f = 0; f < frames; f++)
            {
                pose.SetFromMotion(motion, f);
                set.EncodeInput(synthesizer.FromCanonicalPose(f / 50.0, pose.GlobalPositions, pose.GlobalRotations), x);
                var mapped = new float[63];
                OutputPositionMap.Extend(set, y.AsSpan(f * 133, 133), extended);
                for (int i = 0; i < values.Length; i++) mapped[rows[i]] += values[i] * extended[columns[i]];
                for (int j = 0; j < 21; j++)
                {
                    var expected = set.Heading.PointToLocal(pose.GlobalPositions[j]);
                    var actual = new System.Numerics.Vector3(mapped[3 * j], mapped[3 * j + 1], mapped[3 * j + 2])
                        * bodySize;
                    sum += (actual - expected).Length();
                }
            }
            double mean = sum / (frames * 21);
            Assert.That(mean, Is.LessThan(1e-4), "mean joint distance (m) between the mapped and the true positions");
            Assert.That(JsonValue.ReadFile(Path.Combine(m_Work, "paper", "dataset.json")).TryGet("positionMap", out _),
                Is.False);
        }

        [Test]
        public void YawCopiesTakeBodiesOfTheAskedProportions_AndEachSequenceCarriesItsOwnBodyAndContacts()
        {
            var input = CopyTakes("cmu-val", count: 1);
            Build(new DatasetOptions
            {
                Inputs = new[] { input }, YawCopies = 6, Jobs = 1, BoneScale = 0,
                ArmSpanRange = (0.80f, 0.84f), HipHeightRange = (0.60f, 0.62f),
            });
            var json = JsonValue.ReadFile(Path.Combine(m_Work, "out", "dataset.json"));
            var sequences = json["sequences"].Items.ToArray();
            var bodies = NpyWriter.Read(Path.Combine(m_Work, "out", json["files"]["bodies"].AsString()),
                out long rows, out int columns);
            Assert.That(rows, Is.EqualTo(sequences.Length));
            Assert.That(columns, Is.EqualTo(63), "x, y, z of each canonical joint's rest offset");
            var own = BodyProportions.FromRestPose(
                CanonicalMotionLoader.Load(Path.Combine(input, s_Takes[0])).Skeleton);
            for (int i = 0; i < sequences.Length; i++)
            {
                var offsets = new System.Numerics.Vector3[21];
                for (int j = 0; j < 21; j++)
                    offsets[j] = new System.Numerics.Vector3(bodies[i * 63 + 3 * j], bodies[i * 63 + 3 * j + 1],
                        bodies[i * 63 + 3 * j + 2]);
                var body = CanonicalSkeleton.Create(offsets);
                Assert.That(BodySize.FromRestPose(body), Is.EqualTo(1f).Within(1e-4f), "rows are in body sizes");
                var shape = BodyProportions.FromRestPose(body);
                Assert.That(shape.ArmSpan, Is.EqualTo((float)sequences[i]["armSpan"].AsDouble()).Within(1e-4f));
                Assert.That(shape.HipHeight, Is.EqualTo((float)sequences[i]["hipHeight"].AsDouble()).Within(1e-4f));
                bool copy = sequences[i]["yawDegrees"].AsDouble() != 0;
                Assert.That(shape.ArmSpan, copy ? Is.InRange(0.80f - 1e-3f, 0.84f + 1e-3f)
                    : Is.EqualTo(own.ArmSpan).Within(1e-4f), $"sequence {i}'s arm span");
                Assert.That(shape.HipHeight, copy ? Is.InRange(0.60f - 1e-3f, 0.62f + 1e-3f)
                    : Is.EqualTo(own.HipHeight).Within(1e-4f), $"sequence {i}'s hip height");
            }

            // Inputs carry each sequence's proportions; targets end with 0/1 contact labels, some of each.
            var x = NpyWriter.Read(Path.Combine(m_Work, "out", "x.npy"), out _, out _);
            var y = NpyWriter.Read(Path.Combine(m_Work, "out", "y.npy"), out long frames, out _);
            int start = (int)sequences[3]["start"].AsDouble();
            Assert.That(x[start * 37 + 35], Is.EqualTo((float)sequences[3]["armSpan"].AsDouble()).Within(1e-6f));
            var contacts = Enumerable.Range(0, (int)frames).SelectMany(f => Enumerable.Range(129, 4)
                .Select(c => y[f * 133 + c])).ToArray();
            Assert.That(contacts.All(v => v == 0 || v == 1), Is.True);
            Assert.That(contacts.Average(), Is.InRange(0.05, 0.95), "a walk has its feet down and up");
            Assert.That(() => new DatasetBuilder(new DatasetOptions { ArmSpanRange = (0.2f, 0.9f) }),
                Throws.ArgumentException.With.Message.Contains("--arm-span"));
        }

        [Test]
        public void UnknownProportions_AreFedAsZero_InTheAskedShareOfSequences_AndTheTargetsStayTheBodys()
        {
            var input = CopyTakes("cmu-val", count: 1);
            Build(new DatasetOptions { Inputs = new[] { input }, YawCopies = 9, Jobs = 1 }, "known");
            Build(new DatasetOptions
            {
                Inputs = new[] { input }, YawCopies = 9, Jobs = 1, UnknownArmSpan = 0.5f, UnknownHipHeight = 1,
            }, "unknown");
            var sequences = JsonValue.ReadFile(Path.Combine(m_Work, "unknown", "dataset.json"))["sequences"].Items
                .ToArray();
            var x = NpyWriter.Read(Path.Combine(m_Work, "unknown", "x.npy"), out _, out _);
            int armUnknown = 0;
            foreach (var s in sequences)
            {
                int start = (int)s["start"].AsDouble();
                float arm = (float)s["given"][0].AsDouble(), hips = (float)s["given"][1].AsDouble();
                Assert.That(hips, Is.EqualTo(0f), "every hip height left unknown");
                var typical = HeadAlignedFeatureSet.TypicalProportions;
                Assert.That(x[start * 37 + 36], Is.EqualTo(typical.HipHeight), "fed as the typical body's");
                Assert.That(x[start * 37 + 35], Is.EqualTo(arm == 0 ? typical.ArmSpan : arm));
                if (arm == 0) armUnknown++;
                else Assert.That(arm, Is.EqualTo((float)s["armSpan"].AsDouble()).Within(1e-6f), "or the body's own");
            }
            Assert.That(armUnknown, Is.InRange(1, sequences.Length - 1), "about half the arm spans left unknown");
            Assert.That(File.ReadAllBytes(Path.Combine(m_Work, "unknown", "y.npy")),
                Is.Not.Empty.And.Length.EqualTo(File.ReadAllBytes(Path.Combine(m_Work, "known", "y.npy")).Length));
            Assert.That(() => new DatasetBuilder(new DatasetOptions { UnknownHipHeight = 2 }),
                Throws.ArgumentException.With.Message.Contains("probabilities"));
        }

        [Test]
        public void ASimulatedTrackingLoss_ChangesTheInputsWhileItLasts_AndNeverTheTargets()
        {
            var path = Path.Combine(TestData.RequireData("cmu-val"), s_Takes[0]);
            var motion = MotionEdits.Slice(CanonicalMotionLoader.Load(BvhReader.Read(path), out _), 0, 150);
            var resampled = Core.Kinematics.MotionResampler.Resample(motion, 50);
            int frames = resampled.FrameCount;
            var losses = new byte[frames];
            for (int f = 20; f < 40; f++) losses[f] = 2; // the left hand, 0.4 s
            var set = new HeadAlignedFeatureSet();
            var x = new float[frames * 37];
            var y = new float[frames * 133];
            var xl = new float[frames * 37];
            var yl = new float[frames * 133];
            DatasetBuilder.EncodeMotion(resampled, set, new TrackerSynthesizer(),
                new CanonicalPose(resampled.Skeleton), x, y);
            DatasetBuilder.EncodeMotion(resampled, set, new TrackerSynthesizer(), new CanonicalPose(resampled.Skeleton),
                xl, yl, losses);

            // The true pose, lost or not (in the heading frame of the head, which went through the guard: float
            // rounding).
            Assert.That(CanonicalTestMotion.MaxDifference(yl, y), Is.LessThan(1e-5f), "targets");
            int left = set.Inputs.First(i => i.Name == "leftHand.position").Offset;
            for (int f = 0; f < frames; f++)
            {
                float difference = 0;
                for (int c = 0; c < 37; c++)
                    difference = Math.Max(difference, Math.Abs(xl[f * 37 + c] - x[f * 37 + c]));
                if (f < 20 || f > 40)
                    Assert.That(difference, Is.LessThan(1e-5f),
                        $"frame {f}: outside the loss the inputs are the clean ones");
                if (f >= 25 && f < 40)
                    Assert.That(Math.Abs(xl[f * 37 + left] - x[f * 37 + left])
                        + Math.Abs(xl[f * 37 + left + 2] - x[f * 37 + left + 2]), Is.GreaterThan(1e-4f),
                        $"frame {f}: the lost hand is held, not seen");
            }
        }

        [Test]
        public void TrackingLossSchedules_HaveTheirRate_AndTheirLengths_AndMirrorTheHands()
        {
            var random = new Random(3);
            var mask = TrackingLosses.Draw(50 * 600, 50, 6, random); // ten minutes at six a minute
            int count = TrackingLosses.Count(mask);
            Assert.That(count, Is.InRange(40, 80), "about 60 losses");
            int run = 0, longest = 0;
            foreach (byte m in mask) { run = m != 0 ? run + 1 : 0; longest = Math.Max(longest, run); }
            Assert.That(longest, Is.LessThanOrEqualTo(2 * 75 + 1), "a loss lasts at most 1.5 s (two may touch)");
            Assert.That(TrackingLosses.Mirror(new byte[] { 1, 2, 4, 7, 6 }), Is.EqualTo(new byte[] { 1, 4, 2, 7, 6 }));
            Assert.That(TrackingLosses.Mirror(null), Is.Null);
        }

        [Test]
        public void EveryFileIsReportedOnce_WithTheCount_WhicheverThreadDidIt()
        {
            var input = Path.Combine(m_Work, "sample");
            Directory.CreateDirectory(input);
            var walk = TestData.PackageFile(Path.Combine("Samples~", "Mocap Playback", "walk.bvh"));
            File.Copy(walk, Path.Combine(input, "a.bvh"));
            File.Copy(walk, Path.Combine(input, "b.bvh"));
            var progress = new Recorder<DatasetProgress>();

            var options = new DatasetOptions
            {
                Inputs = new[] { input }, Output = Path.Combine(m_Work, "out"), Jobs = 2,
            };

            var result = new DatasetBuilder(options).Build(progress);

            Assert.That(result.Written, Is.True);
            Assert.That(progress.Reports.Select(r => r.FilesDone), Is.EquivalentTo(new[] { 1, 2 }));
            Assert.That(progress.Reports.Select(r => r.FileCount), Is.All.EqualTo(2));
            Assert.That(progress.Reports.Select(r => r.File.File.Name),
                Is.EquivalentTo(new[] { "sample/a.bvh", "sample/b.bvh" }));
            Assert.That(progress.Reports.Select(r => r.File), Is.EquivalentTo(result.Files));
        }

        sealed class Recorder<T> : IProgress<T>
        {
            readonly object m_Gate = new object();
            readonly System.Collections.Generic.List<T> m_Reports = new System.Collections.Generic.List<T>();

            public T[] Reports
            {
                get
                {
                    lock (m_Gate) return m_Reports.ToArray();
                }
            }

            public void Report(T value)
            {
                lock (m_Gate) m_Reports.Add(value);
            }
        }

        static void Encode(Core.Kinematics.SkeletalMotion motion, out float[] x, out float[] y)
        {
            var set = new HeadAlignedFeatureSet();
            x = new float[motion.FrameCount * set.InputSize];
            y = new float[motion.FrameCount * set.OutputSize];
            DatasetBuilder.EncodeMotion(motion, set, new TrackerSynthesizer(),
                new CanonicalPose(motion.Skeleton), x, y);
        }

        DatasetBuilder.Result Build(DatasetOptions options, string output = "out")
        {
            options.Output = Path.Combine(m_Work, output);
            return new DatasetBuilder(options).Build();
        }

        /// <summary>
        /// Copies the first <paramref name="count"/> test takes into work/folder, optionally editing the root channels
        /// of each motion line (the callback gets the file frame number and the line's values).
        /// </summary>
        string CopyTakes(string folder, int count = 2, Action<int, string[]> edit = null)
        {
            var source = TestData.RequireData(folder);
            var target = Path.Combine(m_Work, folder);
            Directory.CreateDirectory(target);
            foreach (var take in s_Takes.Take(count))
            {
                var lines = File.ReadAllLines(Path.Combine(source, take));
                if (edit != null)
                {
                    int motion = Array.FindIndex(lines, l => l.StartsWith("Frame Time", StringComparison.Ordinal)) + 1;
                    for (int i = motion; i < lines.Length; i++)
                    {
                        if (lines[i].Trim().Length == 0) continue;
                        var values = lines[i].Split(' ', StringSplitOptions.RemoveEmptyEntries);
                        edit(i - motion, values);
                        lines[i] = string.Join(" ", values);
                    }
                }
                File.WriteAllLines(Path.Combine(target, take), lines);
            }
            return target;
        }
    }
}
