using System;
using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Tracking;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Tests.Tools.Alignment
{
    /// <summary>
    /// <see cref="RecordingAligner"/> on recordings synthesised from a take with a known clock: the offset found within
    /// 2 ms, a 200 ppm drift within 20 ppm, a dropped second located, at 90 Hz against a 120 Hz take, with device
    /// noise;
    /// and bad pairs refused with what is wrong. Procedural takes always, the real take when ../shared/data is here.
    /// </summary>
    public class RecordingAlignerTests
    {
        static MocapTake s_Procedural;

        static MocapTake Procedural => s_Procedural ??= AlignmentTestTakes.Procedural();

        // Realistic device noise: 1.5 mm per axis, 0.3 degrees.
        static RecordingSimulation Noisy(double start, double clockStart) => new RecordingSimulation
        {
            Rate = 90,
            Start = start,
            ClockStart = clockStart,
            PositionNoise = 0.0015,
            RotationNoiseDegrees = 0.3,
            Offsets = new DeviceOffsets
            {
                Head = new DeviceOffset(new Vector3(0, 0.09f, 0.11f), Quaternion.Identity),
                LeftHand = new DeviceOffset(new Vector3(-0.07f, 0, 0.02f), Quaternion.Identity),
                RightHand = new DeviceOffset(new Vector3(0.07f, 0, 0.02f), Quaternion.Identity),
            },
            SpaceYawDegrees = 40,
            SpaceMove = new Vector3(0.8f, 0, -1.5f),
        };

        static AlignmentResult Align(MocapTake take, RecordingSimulation simulation, AlignmentOptions options = null)
        {
            var recording = RecordingSimulator.Simulate(take, simulation);
            var result = new RecordingAligner(options).Align(recording, take, "simulated.csv");
            TestContext.Out.WriteLine(
                $"{Path.GetFileName(take.Path)}: offset {result.Offset:0.000000} s (planted " +
                $"{simulation.Start - simulation.ClockStart:0.000000}, error " +
                $"{(result.Offset - (simulation.Start - simulation.ClockStart)) * 1000:0.000} ms), clock " +
                $"{result.Clock.RecordingClockPpm:0.0} ppm (planted {simulation.ClockPpm}), " +
                $"{result.Drops.Count} drop(s), chunks used {result.Chunks.Count(c => c.Used)}/{result.Chunks.Count}");
            foreach (var d in result.Drops)
                TestContext.Out.WriteLine(
                    $"  drop of {d.Seconds:0.0000} s at recording time {d.RecordingTime:0.000} s");
            return result;
        }

        static double Planted(RecordingSimulation s) => s.Start - s.ClockStart;

        [Test]
        public void TheOffsetOfA90HzRecordingOfA120HzTakeIsFoundWithin2Milliseconds()
        {
            var simulation = Noisy(start: 6.4321, clockStart: 352.25);

            var result = Align(Procedural, simulation);

            Assert.That(Math.Abs(result.Offset - Planted(simulation)) * 1000, Is.LessThan(2));
            Assert.That(Math.Abs(result.Clock.RecordingClockPpm), Is.LessThan(20));
            Assert.That(result.Drops, Is.Empty);
            Assert.That(result.Chunks.All(c => c.Used), Is.True);
            Assert.That(result.FitExplained.All(r => r > 0.99), Is.True);
        }

        [Test]
        public void AClockRunning200PpmFastIsMeasuredWithin20Ppm()
        {
            var simulation = Noisy(start: 2.5, clockStart: 0);
            simulation.ClockPpm = 200;

            var result = Align(Procedural, simulation);

            Assert.That(result.Clock.RecordingClockPpm, Is.EqualTo(200).Within(20));
            Assert.That(Math.Abs(result.Offset - Planted(simulation)) * 1000, Is.LessThan(2));
            Assert.That(result.Drops, Is.Empty);
        }

        [Test]
        public void ADroppedSecondIsFoundAndLocatedAndTheClockStaysRight()
        {
            var simulation = Noisy(start: 1.75, clockStart: 100);
            simulation.ClockPpm = -150;
            simulation.Drops.Add((41.3, 1.0));

            var result = Align(Procedural, simulation);

            Assert.That(result.Drops, Has.Count.EqualTo(1));
            var drop = result.Drops[0];
            Assert.That(drop.Seconds, Is.EqualTo(1.0).Within(0.002));
            double expected = simulation.ClockStart + 41.3 * (1 - 150e-6);
            TestContext.Out.WriteLine($"  located {(drop.RecordingTime - expected) * 1000:0} ms from the truth");
            Assert.That(Math.Abs(drop.RecordingTime - expected), Is.LessThan(0.5), "located within half a second");
            Assert.That(result.Clock.RecordingClockPpm, Is.EqualTo(-150).Within(20));
            Assert.That(Math.Abs(result.Offset - Planted(simulation)) * 1000, Is.LessThan(2));
            Assert.That(result.Clock.Segments, Has.Count.EqualTo(2));
        }

        [Test]
        public void OnTheRealTake_TheOffsetOfANoisy90HzRecordingIsFoundWithin2Milliseconds()
        {
            var take = AlignmentTestTakes.Real();
            var simulation = Noisy(start: 3.1416, clockStart: 1000);

            var result = Align(take, simulation);

            Assert.That(Math.Abs(result.Offset - Planted(simulation)) * 1000, Is.LessThan(2));
            Assert.That(result.Drops, Is.Empty);
        }

        [Test]
        public void OnTheRealTake_200PpmOfDriftAndADroppedSecondAreFound()
        {
            var take = AlignmentTestTakes.Real();
            var simulation = Noisy(start: 0.5, clockStart: 20);
            simulation.ClockPpm = 200;
            simulation.Drops.Add((21.7, 1.0));

            var result = Align(take, simulation, new AlignmentOptions { Chunk = 5 });

            Assert.That(result.Clock.RecordingClockPpm, Is.EqualTo(200).Within(20));
            Assert.That(Math.Abs(result.Offset - Planted(simulation)) * 1000, Is.LessThan(2));
            Assert.That(result.Drops, Has.Count.EqualTo(1));
            double expected = simulation.ClockStart + 21.7 * (1 + 200e-6);
            TestContext.Out.WriteLine(
                $"  located {(result.Drops[0].RecordingTime - expected) * 1000:0} ms from the truth");
            Assert.That(Math.Abs(result.Drops[0].RecordingTime - expected), Is.LessThan(5), "within one chunk");
            Assert.That(result.Drops[0].Seconds, Is.EqualTo(1.0).Within(0.002));
        }
    }
}
