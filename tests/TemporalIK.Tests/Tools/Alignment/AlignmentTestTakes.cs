using System;
using System.IO;
using System.Numerics;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Tests.Features;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Tests.Tools.Alignment
{
    /// <summary>
    /// Takes to synthesise recordings from: a procedural one made in code (no repetition a correlation could mistake
    /// for the true lag: every joint swings by a sum of sinusoids of random frequencies, the body crouches at random
    /// times), and a real one from ../shared/data.
    /// </summary>
    public static class AlignmentTestTakes
    {
        /// <summary>The longest take of cmu-train (subject 01, 43 s at 120 Hz).</summary>
        public const string RealTake = "cmu-train/01_06.bvh";

        /// <summary>The procedural take as a BVH document (centimetres, right-handed, read back as the ACCAD
        /// rig).</summary>
        public static BvhDocument ProceduralDocument(double seconds = 90, double frameRate = 120, int seed = 1)
        {
            var motion = ProceduralMotion(seconds, frameRate, seed);
            return SkeletalMotionExporter.ToBvh(motion,
                new BvhExportSettings { UnitScale = 0.01f, SourceName = $"procedural-{seed}.bvh" });
        }

        /// <summary>The procedural take, read as alignment reads a file.</summary>
        public static MocapTake Procedural(double seconds = 90, double frameRate = 120, int seed = 1) =>
            MocapTake.FromDocument(ProceduralDocument(seconds, frameRate, seed));

        /// <summary>Writes the procedural take to <paramref name="path"/>.</summary>
        public static string WriteProcedural(string path, double seconds = 90, double frameRate = 120, int seed = 1)
        {
            BvhWriter.Write(ProceduralDocument(seconds, frameRate, seed), path);
            return path;
        }

        /// <summary>The real take; skips the test when ../shared/data is not here.</summary>
        public static MocapTake Real() => MocapTake.Load(RealPath());

        /// <summary>Path of the real take; skips the test when ../shared/data is not here.</summary>
        public static string RealPath() => Path.Combine(TestData.RequireData("cmu-train"), "01_06.bvh");

        /// <summary>Canonical motion: random swings of every joint, a wandering, turning walk, crouches.</summary>
        public static SkeletalMotion ProceduralMotion(double seconds, double frameRate, int seed)
        {
            var skeleton = CanonicalTestMotion.Skeleton();
            var random = new Random(seed);
            int n = skeleton.JointCount, frames = (int)(seconds * frameRate) + 1;
            const int Waves = 5;
            var frequency = new double[n, 3, Waves];
            var phase = new double[n, 3, Waves];
            var amplitude = new double[n, 3, Waves];
            for (int j = 0; j < n; j++)
                for (int a = 0; a < 3; a++)
                    for (int w = 0; w < Waves; w++)
                    {
                        frequency[j, a, w] = 0.4 + 3.6 * random.NextDouble();
                        phase[j, a, w] = 2 * Math.PI * random.NextDouble();
                        amplitude[j, a, w] = (j == 6 || j == 10 ? 0.35 : 0.12) * random.NextDouble();
                    }
            var crouches = new double[(int)(seconds / 4) + 1];
            for (int c = 0; c < crouches.Length; c++) crouches[c] = c * 4 + 4 * random.NextDouble();

            var positions = new Vector3[frames * n];
            var rotations = new Quaternion[frames * n];
            for (int f = 0; f < frames; f++)
            {
                double t = f / frameRate;
                for (int j = 0; j < n; j++)
                {
                    var angles = new double[3];
                    for (int a = 0; a < 3; a++)
                        for (int w = 0; w < Waves; w++)
                            angles[a] += amplitude[j, a, w] * Math.Sin(frequency[j, a, w] * t + phase[j, a, w]);
                    rotations[f * n + j] = Quaternion.Normalize(
                        Quaternion.CreateFromAxisAngle(Vector3.UnitY, (float)angles[1])
                        * Quaternion.CreateFromAxisAngle(Vector3.UnitX, (float)angles[0])
                        * Quaternion.CreateFromAxisAngle(Vector3.UnitZ, (float)angles[2]));
                    positions[f * n + j] = skeleton.RestOffsets[j];
                }
                double crouch = 0;
                foreach (double at in crouches) crouch += Math.Exp(-(t - at) * (t - at) / (2 * 0.35 * 0.35));
                double yaw = 0.3 * t + 0.6 * Math.Sin(0.23 * t);
                rotations[f * n] = Quaternion.CreateFromAxisAngle(Vector3.UnitY, (float)yaw) * rotations[f * n];
                positions[f * n] = skeleton.RestOffsets[0] + new Vector3((float)(1.2 * Math.Sin(0.11 * t)),
                    (float)(-0.28 * Math.Min(1, crouch)), (float)(0.9 * Math.Sin(0.07 * t + 1)));
            }
            // Stand on the floor: no foot joint below y = 0 (a data set would lift the take otherwise).
            var motion = new SkeletalMotion(skeleton, frameRate, frames, positions, rotations);
            var global = new Vector3[n];
            var globalRotations = new Quaternion[n];
            float lowest = float.MaxValue;
            for (int f = 0; f < frames; f++)
            {
                ForwardKinematics.Compute(motion, f, global, globalRotations);
                foreach (int j in new[] { 15, 16, 19, 20 }) lowest = Math.Min(lowest, global[j].Y);
            }
            if (lowest < 0)
                for (int f = 0; f < frames; f++) positions[f * n] += new Vector3(0, -lowest, 0);
            return motion;
        }
    }
}
