using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Bvh;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;

namespace TemporalIK.Tests.Retargeting
{
    /// <summary>Every BVH file of the shared data retargets onto the canonical skeleton with its joints where the source has them.</summary>
    public class RetargetingDataTests
    {
        /// <summary>Frames compared per file: every 4th (a file's motion at 120 fps changes little in 1/30 s).</summary>
        const int k_FrameStep = 4;

        sealed class JointError
        {
            public double Sum;
            public double Max;
            public long Count;
            public string WorstAt;

            public void Add(double d, string where)
            {
                Sum += d;
                Count++;
                if (d > Max)
                {
                    Max = d;
                    WorstAt = where;
                }
            }

            public double Mean => Count == 0 ? 0 : Sum / Count;
        }

        [Test]
        public void EveryFileRetargetsWithSameNamedJointsInPlace()
        {
            var root = TestData.RequireData();
            var files = Directory.GetFiles(root, "*.bvh", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal).ToArray();
            var rigs = RigProfile.KnownRigs.Select(r => r.Name).ToArray();
            var errors = new Dictionary<string, JointError[]>();
            foreach (var rig in rigs.Append("all"))
                errors[rig] = Enumerable.Range(0, CanonicalSkeleton.JointCount).Select(_ => new JointError()).ToArray();
            var filesPerRig = rigs.ToDictionary(r => r, _ => 0);
            long frames = 0;
            var clock = Stopwatch.StartNew();

            foreach (var path in files)
            {
                var doc = BvhReader.Read(path);
                var rig = RigProfile.Detect(doc);
                var source = BvhMotionImporter.Import(doc, rig.CreateImportSettings());
                var canonical = CanonicalRetargeter.Retarget(source, rig);
                var map = CanonicalRetargeter.MapJoints(source.Skeleton, rig);
                filesPerRig[rig.Name]++;

                var sourcePositions = new Vector3[source.Skeleton.JointCount];
                var sourceRotations = new Quaternion[source.Skeleton.JointCount];
                var positions = new Vector3[CanonicalSkeleton.JointCount];
                var rotations = new Quaternion[CanonicalSkeleton.JointCount];
                var name = Path.GetFileName(path);
                for (int f = 0; f < source.FrameCount; f += k_FrameStep)
                {
                    ForwardKinematics.Compute(source, f, sourcePositions, sourceRotations);
                    ForwardKinematics.Compute(canonical, f, positions, rotations);
                    for (int c = 0; c < CanonicalSkeleton.JointCount; c++)
                    {
                        double d = Vector3.Distance(positions[c], sourcePositions[map[c]]);
                        errors[rig.Name][c].Add(d, $"{name} frame {f}");
                        errors["all"][c].Add(d, $"{name} frame {f}");
                    }
                    frames++;
                }
            }
            clock.Stop();

            var output = TestContext.Out;
            output.WriteLine($"Retargeting error, canonical joint vs the source's same-named joint, cm: {files.Length} files " +
                $"({string.Join(", ", rigs.Select(r => $"{r} {filesPerRig[r]}"))}), {frames} frames (every {k_FrameStep}th), {clock.Elapsed.TotalSeconds:F1} s");
            output.WriteLine($"{"joint",-14}" + string.Concat(rigs.Append("all").Select(r => $"{r + " mean",12}{r + " max",11}")) + "  worst at");
            for (int c = 0; c < CanonicalSkeleton.JointCount; c++)
            {
                var line = $"{CanonicalSkeleton.JointNames[c],-14}";
                foreach (var r in rigs.Append("all"))
                    line += $"{errors[r][c].Mean * 100,12:F3}{errors[r][c].Max * 100,11:F3}";
                output.WriteLine(line + "  " + errors["all"][c].WorstAt);
            }

            Assert.That(files.Length, Is.GreaterThan(300));
            foreach (int c in new[] { CanonicalSkeleton.Head, CanonicalSkeleton.LeftHand, CanonicalSkeleton.RightHand })
                Assert.That(errors["all"][c].Max, Is.LessThan(0.01), $"{CanonicalSkeleton.JointNames[c]} max error (m), at {errors["all"][c].WorstAt}");
            for (int c = 0; c < CanonicalSkeleton.JointCount; c++)
                Assert.That(errors["all"][c].Mean, Is.LessThan(0.02), $"{CanonicalSkeleton.JointNames[c]} mean error (m)");
        }
    }
}
