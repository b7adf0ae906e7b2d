using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Features;

namespace TemporalIK.Tests.PostProcessing
{
    /// <summary>
    /// Foot locking driven by a model's contact probabilities (<see cref="FootContacts"/>) in the grounding stage.
    /// </summary>
    public class FootLockingTests
    {
        const float Dt = 0.02f;
        const int N = CanonicalSkeleton.JointCount;
        static readonly Skeleton s_Skeleton = CanonicalTestMotion.Skeleton();

        // Grounding only, the floor under the rest pose's toes; rigid locks that break out of reach after lowering
        // the body up to 5 cm (the defaults' follow and slide have tests of their own below).
        static PoseProcessorSettings Grounding()
        {
            var s = PoseProcessorSettings.None;
            s.Grounding = true;
            s.FloorHeight = new CanonicalPose(s_Skeleton).GlobalPositions[CanonicalSkeleton.LeftToeBase].Y;
            s.LockFollowSeconds = 0;
            s.SlideOutOfReach = false;
            s.MaxHipDrop = 0.05f;
            return s;
        }

        [Test]
        public void AHeldLockSettlesOnTheMeanOfWhereTheNetworkShowsTheFoot_MovingFarLessThanIt()
        {
            var settings = Grounding();
            settings.LockFollowSeconds = 3;
            var processor = new PoseProcessor(settings);
            var random = new Random(5);
            var mean = Ankle(Crouched(Vector3.Zero));
            float networkPath = 0, lockPath = 0;
            Vector3 previousNetwork = default, previous = default, first = default;
            for (int f = 0; f < 100; f++)
            {
                // The network shows the planted foot 2 cm either way of where it stands, at random each tick.
                var noise = new Vector3((float)(random.NextDouble() * 0.04 - 0.02), 0,
                    (float)(random.NextDouble() * 0.04 - 0.02));
                var pose = Crouched(noise);
                var network = Ankle(pose);
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(0.9f, 0.9f));
                var ankle = Ankle(pose);
                if (f == 0) first = network;
                if (f > 0)
                {
                    networkPath += Vector3.Distance(network, previousNetwork);
                    lockPath += Vector3.Distance(ankle, previous);
                }
                previousNetwork = network;
                previous = ankle;
            }
            var settled = previous;
            Assert.That(processor.LeftFoot.InContact, Is.True);
            Assert.That(Horizontal(settled - mean), Is.LessThan(Horizontal(first - mean)).And.LessThan(0.006f),
                "the lock ends nearer the foot's true place than the touch-down tick put it");
            Assert.That(lockPath, Is.LessThan(networkPath / 10), "the planted foot moves a tenth as much as shown");
        }

        [Test]
        public void AHeldFootOutOfReachSlidesOnlyAsFarAsTheLegNeeds_AndStaysPlanted()
        {
            var settings = Grounding();
            settings.SlideOutOfReach = true;
            settings.MaxHipDrop = 0;
            var processor = new PoseProcessor(settings);
            var lockAt = Ankle(Crouched(Vector3.Zero));
            for (int f = 0; f < 40; f++)
            {
                // The network's body rises and walks away from the left foot: after frame 10 the leg, straight,
                // no longer reaches where the foot was planted.
                var pose = Standing(new Vector3(0, 0, 0.006f * Math.Max(0, f - 10)));
                if (f < 10) pose = Crouched(Vector3.Zero);
                var network = Ankle(pose);
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(0.9f, 0.1f));
                var ankle = Ankle(pose);
                Assert.That(processor.LeftFoot.InContact, Is.True, $"frame {f}: still planted");
                float leg = Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.LeftUpLeg],
                    pose.GlobalPositions[CanonicalSkeleton.LeftLeg]) + Vector3.Distance(
                    pose.GlobalPositions[CanonicalSkeleton.LeftLeg], ankle);
                Assert.That(Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.LeftUpLeg], ankle),
                    Is.LessThanOrEqualTo(leg + 1e-4f), $"frame {f}: the leg reaches the foot");
                // Never further from where it was planted than the network's foot is.
                Assert.That(Horizontal(ankle - lockAt), Is.LessThanOrEqualTo(Horizontal(network - lockAt) + 1e-3f),
                    $"frame {f}");
            }
            Assert.That(processor.HipDrop, Is.EqualTo(0));
        }

        static float Horizontal(Vector3 v) => MathF.Sqrt(v.X * v.X + v.Z * v.Z);

        static FootContacts Contacts(float left, float right, float leftToe = float.NaN) => new FootContacts
        {
            LeftHeel = left,
            LeftToe = float.IsNaN(leftToe) ? left : leftToe,
            RightHeel = right,
            RightToe = right,
            Known = true,
        };

        // The rest pose (legs straight, toes on the floor) moved by an offset.
        static CanonicalPose Standing(Vector3 offset)
        {
            var pose = new CanonicalPose(s_Skeleton);
            pose.RootPosition += offset;
            pose.ComputeGlobals();
            return pose;
        }

        // Knees bent by theta (thighs forward, shins back, feet flat), the hips lowered to keep the feet where they
        // were, moved by an offset.
        static CanonicalPose Crouched(Vector3 offset, float theta = 0.35f)
        {
            var pose = new CanonicalPose(s_Skeleton);
            foreach (int upLeg in new[] { CanonicalSkeleton.LeftUpLeg, CanonicalSkeleton.RightUpLeg })
            {
                pose.LocalRotations[upLeg] = Quaternion.CreateFromAxisAngle(Vector3.UnitX, -theta);
                pose.LocalRotations[upLeg + 1] = Quaternion.CreateFromAxisAngle(Vector3.UnitX, 2 * theta);
                pose.LocalRotations[upLeg + 2] = Quaternion.CreateFromAxisAngle(Vector3.UnitX, -theta);
            }
            float drop = 0.85f * (1 - MathF.Cos(theta));
            pose.RootPosition = s_Skeleton.RestOffsets[0] + offset - new Vector3(0, drop, 0);
            pose.ComputeGlobals();
            return pose;
        }

        static TrackerFrame Devices(CanonicalPose pose, double time) => new TrackerFrame
        {
            Time = time,
            Head = new TrackerPose(pose.GlobalPositions[CanonicalSkeleton.Head],
                pose.GlobalRotations[CanonicalSkeleton.Head]),
            LeftHand = new TrackerPose(pose.GlobalPositions[CanonicalSkeleton.LeftHand],
                pose.GlobalRotations[CanonicalSkeleton.LeftHand]),
            RightHand = new TrackerPose(pose.GlobalPositions[CanonicalSkeleton.RightHand],
                pose.GlobalRotations[CanonicalSkeleton.RightHand]),
        };

        static Vector3 Ankle(CanonicalPose pose, int foot = CanonicalSkeleton.LeftFoot) => pose.GlobalPositions[foot];

        [Test]
        public void AFootTheModelHoldsPlantedStaysLockedWhileTheNetworksFootSlides()
        {
            var processor = new PoseProcessor(Grounding());
            var lockAt = Ankle(Crouched(Vector3.Zero));
            for (int f = 0; f < 25; f++)
            {
                // The network slides the whole body forward at 40 cm/s, the left foot lifting 10 cm above the floor
                // by frame 10 (the height lock would let it go); the model says left planted, right in the air.
                var pose = Crouched(new Vector3(0, 0, 0.4f * f * Dt));
                pose.LocalRotations[CanonicalSkeleton.LeftUpLeg] *= Quaternion.CreateFromAxisAngle(Vector3.UnitX,
                    -0.03f * Math.Min(f, 10));
                pose.ComputeGlobals();
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(0.9f, 0.1f));
                Assert.That(processor.LeftFoot.InContact, Is.True, $"frame {f}");
                Assert.That(Vector3.Distance(Ankle(pose), lockAt), Is.LessThan(2e-3f),
                    $"frame {f}: the left ankle stays where contact began");
                Assert.That(processor.RightFoot.InContact, Is.False,
                    $"frame {f}: the right foot is not locked although it slides slowly on the floor");
            }
            Assert.That(processor.HipDrop, Is.EqualTo(0), "the locked foot is within the leg's reach");
        }

        [Test]
        public void TheLockReleasesSmoothlyWhenTheProbabilityDropsBelowTheReleaseThreshold()
        {
            var processor = new PoseProcessor(Grounding());
            var lockAt = Ankle(Crouched(Vector3.Zero));
            Vector3 previous = default;
            int released = -1;
            for (int f = 0; f < 60; f++)
            {
                // The network slides forward at 20 cm/s; the left probability 0.9, then 0.5 (between the release and
                // contact thresholds: still planted), then 0.3 (released).
                var pose = Crouched(new Vector3(0, 0, 0.2f * f * Dt));
                var network = Ankle(pose);
                float p = f < 15 ? 0.9f : f < 30 ? 0.5f : 0.3f;
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(p, 0.9f));
                var ankle = Ankle(pose);
                if (f < 30)
                {
                    Assert.That(processor.LeftFoot.InContact, Is.True, $"frame {f}");
                    Assert.That(Vector3.Distance(ankle, lockAt), Is.LessThan(2e-3f), $"frame {f}");
                }
                else if (released < 0)
                {
                    released = f;
                    Assert.That(processor.LeftFoot.InContact, Is.False, "released as the probability falls below 0.4");
                    Assert.That(Vector3.Distance(ankle, previous), Is.LessThan(4e-3f),
                        "the release starts from rest (slower than the network foot's 4 mm per frame)");
                }
                if (f >= 30 + 11) // the release has eased out (0.2 s)
                    Assert.That(Vector3.Distance(ankle, network), Is.LessThan(1e-3f), $"frame {f}: the network's foot");
                if (f > 30) Assert.That(Vector3.Distance(ankle, previous), Is.LessThan(0.03f), $"frame {f}: no jump");
                previous = ankle;
            }
            Assert.That(processor.RightFoot.InContact, Is.True);
        }

        [Test]
        public void TheHipsLowerForALockJustOutOfReachAndTheLockBreaksBeyondTheLimit()
        {
            var settings = Grounding();
            var processor = new PoseProcessor(settings);
            var lockAt = Ankle(Standing(Vector3.Zero));
            float drop = 0;
            int broke = -1, relocked = -1;
            for (int f = 0; f < 100; f++)
            {
                // Legs straight; the network rises 3 cm by frame 20 (within the 5 cm limit), then 9 cm by frame 50.
                float rise = f < 20 ? 0.03f * f / 20 : f < 40 ? 0.03f : Math.Min(0.09f, 0.03f + 0.06f * (f - 40) / 10);
                var pose = Standing(new Vector3(0, rise, 0));
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(0.9f, 0.9f));
                if (f == 39)
                {
                    drop = processor.HipDrop;
                    Assert.That(processor.LeftFoot.InContact, Is.True);
                    Assert.That(Vector3.Distance(Ankle(pose), lockAt), Is.LessThan(0.01f),
                        "the lowered legs reach the lock (within the soft reach)");
                }
                if (broke < 0 && !processor.LeftFoot.InContact)
                {
                    broke = f;
                    Assert.That(processor.LeftFoot.OutOfReach, Is.True);
                }
                if (broke >= 0 && relocked < 0 && processor.LeftFoot.InContact)
                {
                    relocked = f;
                    Assert.That(Vector3.Distance(processor.LeftFoot.Lock, Ankle(Standing(new Vector3(0, rise, 0)))),
                        Is.LessThan(1e-3f), "locked again where the network shows the foot");
                }
                Assert.That(processor.HipDrop, Is.LessThanOrEqualTo(settings.MaxHipDrop + 1e-6f), $"frame {f}");
            }
            Assert.That(drop, Is.EqualTo(0.03f).Within(0.005f), "lowered by what the lock needs");
            Assert.That(broke, Is.InRange(41, 50), "broken once the rise needs more than 5 cm");
            Assert.That(relocked - broke, Is.GreaterThanOrEqualTo(10),
                "not locked again before the release has eased out (0.2 s), although the contact lasts");
            Assert.That(processor.HipDrop, Is.LessThan(1e-3f), "back up once the new lock is within reach");
        }

        [Test]
        public void AHeelThatLiftsRollsTheFootOverItsPlantedToe()
        {
            var processor = new PoseProcessor(Grounding());
            var toeAt = Crouched(Vector3.Zero).GlobalPositions[CanonicalSkeleton.LeftToeBase];
            float heelRise = 0;
            for (int f = 0; f < 30; f++)
            {
                // From frame 10 the model lifts the left heel (toe still planted) and the network pitches the foot
                // heel-up by up to 0.6 rad, sliding 10 cm/s forward.
                var pose = Crouched(new Vector3(0, 0, 0.1f * f * Dt));
                float pitch = f < 10 ? 0 : Math.Min(0.6f, 0.05f * (f - 10));
                pose.LocalRotations[CanonicalSkeleton.LeftFoot] *= Quaternion.CreateFromAxisAngle(Vector3.UnitX, pitch);
                pose.ComputeGlobals();
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt,
                    Contacts(f < 10 ? 0.9f : 0.1f, 0.9f, leftToe: 0.9f));
                Assert.That(Vector3.Distance(pose.GlobalPositions[CanonicalSkeleton.LeftToeBase], toeAt),
                    Is.LessThan(5e-3f), $"frame {f}: the toe stays planted");
                heelRise = Ankle(pose).Y - Ankle(Crouched(Vector3.Zero)).Y;
            }
            Assert.That(processor.LeftFoot.OnToe, Is.True);
            Assert.That(heelRise, Is.GreaterThan(0.05f), "the heel rises as the network pitches the foot");
        }

        [Test]
        public void ALockedFootKeepsItsYawWhileTheNetworkTurnsIt()
        {
            var processor = new PoseProcessor(Grounding());
            var rest = Standing(Vector3.Zero).GlobalRotations[CanonicalSkeleton.LeftFoot];
            CanonicalPose pose = null;
            for (int f = 0; f < 20; f++)
            {
                pose = Standing(Vector3.Zero);
                pose.LocalRotations[CanonicalSkeleton.LeftFoot] = Quaternion.CreateFromAxisAngle(Vector3.UnitY,
                    0.04f * f);
                pose.ComputeGlobals();
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, Contacts(0.9f, 0.9f));
            }
            double degrees = CanonicalTestMotion.Angle(pose.GlobalRotations[CanonicalSkeleton.LeftFoot], rest) * 180
                / Math.PI;
            Assert.That(degrees, Is.LessThan(0.5), "the network turned the foot 44 degrees; the lock keeps its yaw");
        }

        [Test]
        public void UnknownContactsKeepTheHeightAndSpeedLocks()
        {
            var a = new PoseProcessor(PoseProcessorSettings.Default);
            var b = new PoseProcessor(PoseProcessorSettings.Default);
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 60);
            var pa = new CanonicalPose(s_Skeleton);
            var pb = new CanonicalPose(s_Skeleton);
            for (int f = 0; f < motion.FrameCount; f++)
            {
                pa.SetFromMotion(motion, f);
                pb.SetFromMotion(motion, f);
                var devices = Devices(pa, f * Dt);
                a.Process(pa, devices, f == 0 ? 0 : Dt);
                b.Process(pb, devices, f == 0 ? 0 : Dt, new FootContacts { LeftHeel = 1, RightHeel = 1 });
                Assert.That(pb.GlobalPositions, Is.EqualTo(pa.GlobalPositions), $"frame {f}");
                Assert.That(b.LeftFoot.InContact, Is.EqualTo(a.LeftFoot.InContact));
            }
        }

        [Test]
        public void FootLockingOffLocksNothingButKeepsFeetAboveTheFloor()
        {
            var settings = Grounding();
            settings.FootLocking = false;
            var processor = new PoseProcessor(settings);
            for (int f = 0; f < 20; f++)
            {
                var pose = Crouched(new Vector3(0, -0.05f, 0.1f * f * Dt)); // 5 cm through the floor
                processor.Process(pose, Devices(pose, f * Dt), f == 0 ? 0 : Dt, f % 2 == 0 ? Contacts(1, 1) : default);
                Assert.That(processor.LeftFoot.InContact || processor.RightFoot.InContact, Is.False, $"frame {f}");
                Assert.That(pose.GlobalPositions[CanonicalSkeleton.LeftToeBase].Y,
                    Is.GreaterThanOrEqualTo(settings.FloorHeight - 2e-3f));
            }
        }

        [Test]
        public void ProcessingWithContactsAllocatesNothing()
        {
            var motion = CanonicalTestMotion.Motion(s_Skeleton, 50);
            var processor = new PoseProcessor();
            var poses = new CanonicalPose[motion.FrameCount];
            var frames = new TrackerFrame[motion.FrameCount];
            for (int f = 0; f < motion.FrameCount; f++)
            {
                poses[f] = new CanonicalPose(s_Skeleton);
                poses[f].SetFromMotion(motion, f);
                frames[f] = Devices(poses[f], f * Dt);
            }
            var pose = new CanonicalPose(s_Skeleton);
            void Run(int count)
            {
                for (int i = 0; i < count; i++)
                {
                    var t = poses[i % poses.Length];
                    pose.RootPosition = t.RootPosition + new Vector3(0, 0.04f * (i % 7), 0);
                    Array.Copy(t.LocalRotations, pose.LocalRotations, N);
                    pose.ComputeGlobals();
                    float p = (i / 10) % 2 == 0 ? 0.9f : 0.1f;
                    processor.Process(pose, frames[i % frames.Length], Dt, Contacts(p, 1 - p));
                }
            }
            Assert.That(Allocations.Of(() => Run(1000), warmUp: () => Run(100)), Is.EqualTo(0));
        }

        [Test]
        public void ContactThresholdsOutOfRangeAreRefusedByName()
        {
            var s = PoseProcessorSettings.Default;
            s.ReleaseProbability = 0.7f;
            Assert.That(() => new PoseProcessor(s),
                Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("ReleaseProbability"));
            s = PoseProcessorSettings.Default;
            s.ContactProbability = 1;
            Assert.That(() => new PoseProcessor(s),
                Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("ContactProbability"));
            s = PoseProcessorSettings.Default;
            s.MaxHipDrop = -0.01f;
            Assert.That(() => new PoseProcessor(s),
                Throws.TypeOf<ArgumentOutOfRangeException>().With.Message.Contains("MaxHipDrop"));
        }
    }
}
