using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Calibration;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Features;

namespace TemporalIK.Tests.Calibration
{
    /// <summary>
    /// <see cref="DeviceOffsetSolver"/> recovers offsets planted on a procedural motion's Head and hand joints, with
    /// the noise of real devices, in the mocap's own space and in a tracking space turned and moved from it.
    /// </summary>
    public class DeviceOffsetSolverTests
    {
        const float Deg = MathF.PI / 180f;

        // A headset 9 cm above and 11 cm in front of the Head joint, pitched; controllers held in the fist.
        static DeviceOffsets Planted() => new DeviceOffsets
        {
            Head = new DeviceOffset(new Vector3(0.004f, 0.09f, 0.11f),
                Quaternion.CreateFromYawPitchRoll(0.03f, -0.25f, 0.02f)),
            LeftHand = new DeviceOffset(new Vector3(-0.07f, -0.02f, 0.03f),
                Quaternion.CreateFromYawPitchRoll(1.1f, 0.6f, -0.5f)),
            RightHand = new DeviceOffset(new Vector3(0.075f, -0.025f, 0.02f),
                Quaternion.CreateFromYawPitchRoll(-1.2f, 0.7f, 0.4f)),
        };

        static double Gaussian(Random random) =>
            Math.Sqrt(-2 * Math.Log(1 - random.NextDouble())) * Math.Cos(2 * Math.PI * random.NextDouble());

        static Quaternion Jitter(Random random, double sigmaDegrees)
        {
            var axis = Vector3.Normalize(new Vector3((float)Gaussian(random), (float)Gaussian(random),
                (float)Gaussian(random)));
            return Quaternion.CreateFromAxisAngle(axis, (float)(Gaussian(random) * sigmaDegrees) * Deg);
        }

        /// <summary>
        /// A solver fed every frame of a procedural take: devices at the planted offsets, moved into a tracking space
        /// (turned by <paramref name="yawDegrees"/> and moved by <paramref name="move"/>), with position noise of
        /// <paramref name="noiseMetres"/> and rotation noise of <paramref name="noiseDegrees"/>.
        /// </summary>
        static DeviceOffsetSolver Feed(DeviceOffsets planted, float yawDegrees, Vector3 move, double noiseMetres,
            double noiseDegrees, bool sameSpace, int lostEvery = 0)
        {
            var motion = CanonicalTestMotion.Motion(CanonicalTestMotion.Skeleton(), 1500, 50, seed: 3);
            var space = Quaternion.CreateFromAxisAngle(Vector3.UnitY, yawDegrees * Deg);
            var random = new Random(7);
            var solver = new DeviceOffsetSolver(sameSpace);
            var positions = new Vector3[CanonicalSkeleton.JointCount];
            var rotations = new Quaternion[CanonicalSkeleton.JointCount];
            int[] joints = { CanonicalSkeleton.Head, CanonicalSkeleton.LeftHand, CanonicalSkeleton.RightHand };
            for (int f = 0; f < motion.FrameCount; f++)
            {
                ForwardKinematics.Compute(motion, f, positions, rotations);
                for (int d = 0; d < 3; d++)
                {
                    int j = joints[d];
                    var device = planted[(TrackerDevice)d].Apply(positions[j], rotations[j]);
                    var noise = new Vector3((float)Gaussian(random), (float)Gaussian(random),
                        (float)Gaussian(random)) * (float)noiseMetres;
                    device.Position = Vector3.Transform(device.Position, space) + move + noise;
                    device.Rotation = Quaternion.Normalize(space * device.Rotation * Jitter(random, noiseDegrees));
                    if (lostEvery > 0 && f % lostEvery == 0)
                        device = new TrackerPose(new Vector3(float.NaN), device.Rotation, false);
                    solver.Add((TrackerDevice)d, device, positions[j], rotations[j]);
                }
            }
            return solver;
        }

        static void AssertRecovered(DeviceOffsetSolution solution, DeviceOffsets planted, double millimetres,
            double degrees)
        {
            for (int d = 0; d < 3; d++)
            {
                var device = (TrackerDevice)d;
                var fit = solution[device];
                double distance = Vector3.Distance(fit.Offset.Position, planted[device].Position);
                double angle = CanonicalTestMotion.Angle(fit.Offset.Rotation, planted[device].Rotation) / Deg;
                TestContext.Out.WriteLine($"{device}: offset recovered within {distance * 1000:0.000} mm and " +
                                          $"{angle:0.000} degrees");
                Assert.That(distance * 1000, Is.LessThan(millimetres), $"{device} position, mm");
                Assert.That(angle, Is.LessThan(degrees), $"{device} rotation, degrees");
            }
        }

        [Test]
        public void OffsetsPlantedInTheMocapsOwnSpaceAreRecoveredWithin2MillimetresAnd1Degree()
        {
            var planted = Planted();
            var solution = Feed(planted, 0, Vector3.Zero, 0.002, 0.5, sameSpace: true).Solve();

            AssertRecovered(solution, planted, 2, 1);
            Assert.That(solution.SpaceSolved, Is.False);
            for (int d = 0; d < 3; d++)
            {
                var fit = solution[(TrackerDevice)d];
                Assert.That(fit.Samples, Is.EqualTo(1500));
                // Three axes of 2 mm noise: about 3.5 mm from the devices' own jitter, nothing left unexplained.
                Assert.That(fit.RmsPosition * 1000, Is.InRange(2.5, 4.5));
                Assert.That(fit.RmsRotationDegrees, Is.InRange(0.4, 0.7));
            }
        }

        [Test]
        public void ATrackingSpaceTurnedAndMovedFromTheMocapsIsSolvedWithTheOffsets()
        {
            var planted = Planted();
            var move = new Vector3(1.3f, 0, -0.7f);
            var solution = Feed(planted, 35, move, 0.002, 0.5, sameSpace: false).Solve();

            AssertRecovered(solution, planted, 2, 1);
            Assert.That(solution.SpaceSolved, Is.True);
            Assert.That(solution.SpaceYawDegrees, Is.EqualTo(35).Within(0.2));
            Assert.That(Vector3.Distance(solution.SpaceTranslation, move) * 1000, Is.LessThan(3));
        }

        [Test]
        public void LostSamplesAreLeftOut()
        {
            var planted = Planted();
            var solution = Feed(planted, -120, new Vector3(-0.4f, 0, 2f), 0.001, 0.2, sameSpace: false, lostEvery: 5)
                .Solve();

            AssertRecovered(solution, planted, 2, 1);
            Assert.That(solution[TrackerDevice.Head].Samples, Is.EqualTo(1200));
        }

        [Test]
        public void TakingOneSpaceWhenTheDevicesAreInAnotherShowsInTheResiduals()
        {
            var solution = Feed(Planted(), 35, new Vector3(1.3f, 0, -0.7f), 0.002, 0.5, sameSpace: true).Solve();

            Assert.That(solution[TrackerDevice.Head].RmsRotationDegrees, Is.GreaterThan(10));
        }

        [Test]
        public void NoSamplesIsAClearError()
        {
            var solver = new DeviceOffsetSolver();
            solver.Add(TrackerDevice.Head, new TrackerPose(Vector3.Zero, Quaternion.Identity, false), Vector3.Zero,
                Quaternion.Identity);

            Assert.That(() => solver.Solve(),
                Throws.TypeOf<CalibrationException>().With.Message.Contains("no tracked device samples"));
        }
    }
}
