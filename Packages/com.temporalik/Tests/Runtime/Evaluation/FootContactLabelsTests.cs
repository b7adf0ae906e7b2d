using System;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Tests.Features;

namespace TemporalIK.Tests.Evaluation
{
    /// <summary>
    /// Foot contact labels from mocap (<see cref="FootContactLabels"/>) on hand-made takes: planted feet, a step, a
    /// slide, a raised floor, stairs and short stops.
    /// </summary>
    public class FootContactLabelsTests
    {
        const double Rate = 60;
        const float Body = 1.6f; // band 4.8 cm, speed 0.24 m/s with the defaults
        const int LeftAnkle = 0, LeftToe = 1, RightAnkle = 2, RightToe = 3;
        const float AnkleHeight = 0.08f, ToeHeight = 0.03f;
        static readonly FootContactLabelSettings s_Settings = FootContactLabelSettings.Default;

        // A take of both feet standing still, the left at x = -0.1 and the right at x = 0.1, on a floor at y = floor.
        static Vector3[] Standing(int frames, float floor = 0)
        {
            var p = new Vector3[frames * FootContactLabels.JointCount];
            for (int f = 0; f < frames; f++)
            {
                p[f * 4 + LeftAnkle] = new Vector3(-0.1f, floor + AnkleHeight, 0);
                p[f * 4 + LeftToe] = new Vector3(-0.1f, floor + ToeHeight, 0.13f);
                p[f * 4 + RightAnkle] = new Vector3(0.1f, floor + AnkleHeight, 0);
                p[f * 4 + RightToe] = new Vector3(0.1f, floor + ToeHeight, 0.13f);
            }
            return p;
        }

        // Moves the left foot (ankle and toe) by the offset from frame `from` on.
        static void MoveLeft(Vector3[] p, int frame, Vector3 offset)
        {
            p[frame * 4 + LeftAnkle] += offset;
            p[frame * 4 + LeftToe] += offset;
        }

        // The left foot steps forward `length` metres and up `rise` metres over `seconds` from `start`, lifting 15 cm
        // above its path at mid-swing, and stays there.
        static void Step(Vector3[] p, int frames, double start, double seconds, float length, float rise = 0)
        {
            for (int f = 0; f < frames; f++)
            {
                double u = Math.Clamp((f / Rate - start) / seconds, 0, 1);
                float s = (float)(u * u * (3 - 2 * u));
                MoveLeft(p, f, new Vector3(0, rise * s + 0.15f * (float)Math.Sin(Math.PI * u), length * s));
            }
        }

        static float[] Labels(Vector3[] positions, FootContactLabelSettings settings)
        {
            int frames = positions.Length / FootContactLabels.JointCount;
            var labels = new float[positions.Length];
            FootContactLabels.Label(positions, frames, Rate, Body, settings, labels);
            return labels;
        }

        static float[] Labels(Vector3[] positions) => Labels(positions, s_Settings);

        static float[] Column(float[] labels, int joint)
        {
            var c = new float[labels.Length / 4];
            for (int f = 0; f < c.Length; f++) c[f] = labels[f * 4 + joint];
            return c;
        }

        // Frames where the label changes (the index of the first frame with the new value).
        static int[] Switches(float[] column)
        {
            var switches = new System.Collections.Generic.List<int>();
            for (int f = 1; f < column.Length; f++)
                if (column[f] != column[f - 1]) switches.Add(f);
            return switches.ToArray();
        }

        [Test]
        public void PlantedFeetAreInContactEveryFrame()
        {
            var labels = Labels(Standing(180));
            Assert.That(labels, Is.All.EqualTo(1f));
        }

        [Test]
        public void AStepLiftsTheFootAtLiftOffAndPlantsItAtTouchDownOnly()
        {
            const int frames = 180; // 3 s: stance to 1 s, swing to 1.5 s, stance
            var p = Standing(frames);
            Step(p, frames, 1.0, 0.5, 0.6f);
            var labels = Labels(p);
            foreach (int joint in new[] { LeftAnkle, LeftToe })
            {
                var column = Column(labels, joint);
                var switches = Switches(column);
                Assert.That(switches.Length, Is.EqualTo(2), $"joint {joint}: one lift-off and one touch-down");
                Assert.That(column[0], Is.EqualTo(1f), "planted before the step");
                Assert.That(switches[0] / Rate, Is.EqualTo(1.0).Within(0.05), "lifts off as the step starts");
                Assert.That(switches[1] / Rate, Is.EqualTo(1.5).Within(0.1), "touches down as the step ends");
                Assert.That(column[frames - 1], Is.EqualTo(1f), "planted after the step");
            }
            Assert.That(Column(labels, RightAnkle), Is.All.EqualTo(1f), "the other foot stands throughout");
            Assert.That(Column(labels, RightToe), Is.All.EqualTo(1f));
        }

        [Test]
        public void AFootSlidingOverTheFloorFasterThanTheThresholdIsNotInContact()
        {
            const int frames = 120;
            var p = Standing(frames);
            for (int f = 0; f < frames; f++) MoveLeft(p, f, new Vector3(0, 0, 0.5f * (float)(f / Rate))); // 0.5 m/s
            var labels = Labels(p);
            Assert.That(Column(labels, LeftAnkle), Is.All.EqualTo(0f));
            Assert.That(Column(labels, LeftToe), Is.All.EqualTo(0f));
            Assert.That(Column(labels, RightAnkle), Is.All.EqualTo(1f));
        }

        [Test]
        public void AFootSlidingSlowerThanTheThresholdIsInContact()
        {
            const int frames = 120;
            var p = Standing(frames);
            for (int f = 0; f < frames; f++) MoveLeft(p, f, new Vector3(0, 0, 0.1f * (float)(f / Rate))); // 0.1 m/s
            Assert.That(Column(Labels(p), LeftAnkle), Is.All.EqualTo(1f));
        }

        [Test]
        public void AFootHeldBrieflyInTheAirIsNotInContact()
        {
            // The left foot lifted 20 cm over 0.25 s, held still for 0.5 s (less than a support half window) and put
            // down, in the middle of a 3.5 s take.
            const int frames = 210;
            var p = Standing(frames);
            for (int f = 0; f < frames; f++)
            {
                double t = f / Rate;
                double u = t < 1.25 ? 0 : t < 1.5 ? (t - 1.25) / 0.25 : t < 2 ? 1 : t < 2.25 ? 1 - (t - 2) / 0.25 : 0;
                MoveLeft(p, f, new Vector3(0, 0.2f * (float)(u * u * (3 - 2 * u)), 0));
            }
            var column = Column(Labels(p), LeftAnkle);
            for (int f = (int)(1.5 * Rate); f < (int)(2 * Rate); f++)
                Assert.That(column[f], Is.EqualTo(0f), $"frame {f}: held in the air");
            Assert.That(column[0], Is.EqualTo(1f));
            Assert.That(column[frames - 1], Is.EqualTo(1f));
        }

        [Test]
        public void ATakeOnARaisedFloorIsLabelledAsOnTheFloor()
        {
            const int frames = 180;
            var low = Standing(frames);
            var high = Standing(frames, floor: 0.4f);
            Step(low, frames, 1.0, 0.5, 0.6f);
            Step(high, frames, 1.0, 0.5, 0.6f);
            Assert.That(Labels(high), Is.EqualTo(Labels(low)));
        }

        [Test]
        public void AFootOnABoxIsInContactOnTheBoxAndOnTheFloor()
        {
            // The left foot steps up onto a 20 cm box (four times the band), stands there 1.5 s and steps down; the
            // right stays on the floor.
            const int frames = 300; // stance to 1 s, up to 1.5 s, on the box to 3 s, down to 3.5 s, stance
            var p = Standing(frames);
            for (int f = 0; f < frames; f++)
            {
                double t = f / Rate;
                double up = Math.Clamp((t - 1.0) / 0.5, 0, 1), down = Math.Clamp((t - 3.0) / 0.5, 0, 1);
                float rise = 0.2f * (float)(up * up * (3 - 2 * up) - down * down * (3 - 2 * down));
                float lift = 0.1f * (float)(Math.Sin(Math.PI * up) + Math.Sin(Math.PI * down));
                MoveLeft(p, f, new Vector3(0, rise + lift, 0.3f * (float)(up + down)));
            }
            var column = Column(Labels(p), LeftAnkle);
            var switches = Switches(column);
            Assert.That(switches.Length, Is.EqualTo(4), "up and down: two lift-offs, two touch-downs");
            Assert.That(switches[0] / Rate, Is.EqualTo(1.0).Within(0.05));
            Assert.That(switches[1] / Rate, Is.EqualTo(1.5).Within(0.1), "planted on the box");
            Assert.That(switches[2] / Rate, Is.EqualTo(3.0).Within(0.05));
            Assert.That(switches[3] / Rate, Is.EqualTo(3.5).Within(0.1), "planted on the floor again");
        }

        [Test]
        public void ContactsShorterThanTheMinimumDurationAreDropped()
        {
            // The left foot slides at 0.5 m/s and stops twice on the floor: for 3 frames (0.05 s) and for 12 (0.2 s).
            const int frames = 120;
            var p = Standing(frames);
            float z = 0;
            for (int f = 0; f < frames; f++)
            {
                bool stopped = (f >= 30 && f < 33) || (f >= 70 && f < 82);
                if (!stopped && f > 0) z += 0.5f / (float)Rate;
                MoveLeft(p, f, new Vector3(0, 0, z));
            }
            var settings = s_Settings;
            var column = Column(Labels(p, settings), LeftAnkle);
            Assert.That(Switches(column).Length, Is.EqualTo(2), "only the long stop is a contact");
            Assert.That(column[75], Is.EqualTo(1f));
            Assert.That(column[31], Is.EqualTo(0f), "the short stop is dropped");

            settings.MinContactSeconds = 0;
            var kept = Column(Labels(p, settings), LeftAnkle);
            Assert.That(kept[31], Is.EqualTo(1f), "without a minimum duration the short stop is a contact");
        }

        [Test]
        public void ThresholdsScaleWithTheBodySize()
        {
            // A foot 6 cm above its support: above the band of a 1.6 m body (4.8 cm), within that of a 2.4 m one.
            const int frames = 120;
            var p = Standing(frames);
            for (int f = 40; f < 80; f++) MoveLeft(p, f, new Vector3(0, 0.06f, 0));
            var small = new float[p.Length];
            var tall = new float[p.Length];
            FootContactLabels.Label(p, frames, Rate, 1.6f, s_Settings, small);
            FootContactLabels.Label(p, frames, Rate, 2.4f, s_Settings, tall);
            // Frame 60 is 20 frames from either jump, where the joint is still.
            Assert.That(small[60 * 4 + LeftAnkle], Is.EqualTo(0f));
            Assert.That(tall[60 * 4 + LeftAnkle], Is.EqualTo(1f));
        }

        [Test]
        public void AStandingCanonicalMotionIsInContactEveryFrame()
        {
            var skeleton = CanonicalTestMotion.Skeleton();
            const int frames = 100;
            int n = skeleton.JointCount;
            var positions = new Vector3[frames * n];
            var rotations = new Quaternion[frames * n];
            for (int f = 0; f < frames; f++)
                for (int j = 0; j < n; j++)
                {
                    positions[f * n + j] = skeleton.RestOffsets[j];
                    rotations[f * n + j] = Quaternion.Identity;
                }
            var motion = new SkeletalMotion(skeleton, Rate, frames, positions, rotations);
            var labels = FootContactLabels.Label(motion, s_Settings);
            Assert.That(labels.Length, Is.EqualTo(frames * FootContactLabels.JointCount));
            Assert.That(labels, Is.All.EqualTo(1f));

            var feet = new Vector3[frames * FootContactLabels.JointCount];
            FootContactLabels.FootPositions(motion, feet);
            var pose = new CanonicalPose(skeleton);
            Assert.That(feet[3], Is.EqualTo(pose.GlobalPositions[CanonicalSkeleton.RightToeBase]));
        }

        [Test]
        public void ANonFinitePositionIsRefusedNamingItsFrameAndJoint()
        {
            var p = Standing(10);
            p[7 * 4 + RightToe] = new Vector3(0, float.NaN, 0);
            var labels = new float[p.Length];
            Assert.That(() => FootContactLabels.Label(p, 10, Rate, Body, s_Settings, labels),
                Throws.ArgumentException.With.Message.Contains("frame 7, joint RightToeBase"));
        }

        [Test]
        public void AnImplausibleBodySizeIsRefused()
        {
            var p = Standing(10);
            var labels = new float[p.Length];
            Assert.That(() => FootContactLabels.Label(p, 10, Rate, 0.1f, s_Settings, labels),
                Throws.InstanceOf<ArgumentOutOfRangeException>());
        }
    }
}
