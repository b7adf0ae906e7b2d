using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using TemporalIK.Core.Acclaim;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// Evaluates estimators on folders of mocap (.bvh, .amc): each file is retargeted to the canonical skeleton,
    /// resampled to the model rate, turned into tracker input by FK (as the data set builder does), and fed
    /// tick by tick to every estimator from a fresh state; their poses are scored against the mocap, and their foot
    /// contacts (<see cref="IFootContactEstimator"/>) against the mocap's contact labels
    /// (<see cref="FootContactLabels"/>, default settings, on the resampled motion).
    /// </summary>
    public sealed class EvaluationRunner
    {
        readonly double m_FrameRate;
        readonly TrackerSynthesizer m_Synthesizer;

        /// <summary>A runner stepping estimators at <paramref name="frameRate"/> Hz.</summary>
        /// <param name="frameRate">The model's tick rate, Hz; the mocap is resampled to it.</param>
        /// <param name="offsets">Where the devices sit on their joints for synthesis (null: on them).</param>
        public EvaluationRunner(double frameRate, DeviceOffsets offsets = null)
        {
            m_FrameRate = frameRate;
            m_Synthesizer = new TrackerSynthesizer(offsets);
        }

        /// <summary>
        /// Which skeleton the estimated root position and local rotations are scored on.
        /// <see cref="EvaluationSkeleton.Performer"/> (default): the mocap performer's own canonical skeleton, as an
        /// avatar with the wearer's proportions would show them, so the figures measure the pose, not the guess of bone
        /// lengths. <see cref="EvaluationSkeleton.Estimator"/>: each estimator's own skeleton (the model's reference
        /// scaled to the body size, all a height calibration gives).
        /// </summary>
        public EvaluationSkeleton Skeleton { get; set; } = EvaluationSkeleton.Performer;

        /// <summary>
        /// What estimators are told of each performer's proportions (default: what a T-pose measures).
        /// </summary>
        public EvaluationBody Body { get; set; } = EvaluationBody.TPose;

        /// <summary>
        /// Evaluates every estimator on every BVH file of <paramref name="folders"/> (not searched recursively), in
        /// file-name order; each estimator is reset before each motion.
        /// </summary>
        /// <param name="folders">Folders of BVH files of a known rig.</param>
        /// <param name="estimators">
        /// Stepped in list order every tick, so a <see cref="PostProcessedEstimator"/> goes after its source.
        /// </param>
        /// <param name="progress">Told after each motion, on the calling thread.</param>
        public EvaluationResults Run(IReadOnlyList<string> folders, IReadOnlyList<IPoseEstimator> estimators,
            IProgress<EvaluationProgress> progress = null)
        {
            var results = new EvaluationResults(estimators.Select(e => e.Name).ToList(), m_FrameRate);
            var files = new List<(string folder, string file)>();
            foreach (var folder in folders)
            {
                if (!Directory.Exists(folder))
                    throw new DirectoryNotFoundException($"evaluation folder '{folder}' does not exist");
                var takes = MocapFiles.InFolder(folder, false);
                if (takes.Count == 0)
                    throw new FileNotFoundException($"evaluation folder '{folder}' holds no .bvh or .amc file");
                files.AddRange(takes.Select(f => (folder, f)));
            }
            for (int i = 0; i < files.Count; i++)
            {
                var (folder, file) = files[i];
                var truth = MotionResampler.Resample(CanonicalMotionLoader.Load(file), m_FrameRate);
                EvaluateMotion(results, FolderName(folder), Path.GetFileName(file), truth, estimators);
                progress?.Report(new EvaluationProgress(i + 1, files.Count, Path.GetFileName(file)));
            }
            return results;
        }

        void EvaluateMotion(EvaluationResults results, string folder, string motionName, SkeletalMotion truth,
            IReadOnlyList<IPoseEstimator> estimators)
        {
            float bodySize = BodySize.FromRestPose(truth.Skeleton);
            if (!BodySize.IsPlausible(bodySize))
                throw new InvalidDataException(
                    $"{motionName}: the performer's rest pose stands {bodySize:0.###} m tall (head above the lowest " +
                    $"joint); expected {BodySize.MinMetres} to {BodySize.MaxMetres} m");
            var labels = new float[truth.FrameCount * FootContactLabels.JointCount];
            FootContactLabels.Label(truth, bodySize, FootContactLabelSettings.Default, labels);
            var own = BodyProportions.FromRestPose(truth.Skeleton);
            var told = Body == EvaluationBody.Full ? own
                : Body == EvaluationBody.None ? BodyProportions.Unknown : new BodyProportions(own.ArmSpan, 0);
            var recording = m_Synthesizer.Synthesize(truth);
            var truthPose = new CanonicalPose(truth.Skeleton);
            var reposed = new CanonicalPose(truth.Skeleton);
            var motion = results.AddMotion(folder, motionName, truth.FrameCount, bodySize);
            var accumulators = new PoseErrorAccumulator[estimators.Count][];
            var contacts = new FootContactAccumulator[estimators.Count][];
            for (int e = 0; e < estimators.Count; e++)
            {
                var estimator = estimators[e];
                estimator.BodySize = bodySize;
                if (estimator is IProportionsAware body) body.SetProportions(told);
                if (estimator is IScoringSkeletonAware aware)
                    aware.SetScoringSkeleton(Skeleton == EvaluationSkeleton.Performer ? truth.Skeleton : null);
                estimator.Reset();
                if (estimator is IRecordingAware offline) offline.SetRecording(recording);
                accumulators[e] = new[]
                {
                    motion.Accumulators[e], results.Folder(folder).Accumulators[e], results.Overall.Accumulators[e],
                };
                foreach (var a in accumulators[e]) a.BeginMotion(truth.Skeleton);
                contacts[e] = new[]
                {
                    motion.Contacts[e], results.Folder(folder).Contacts[e], results.Overall.Contacts[e],
                };
            }
            // Tick by tick, every estimator in list order: a post-processed estimator reads the pose its source has
            // just made.
            for (int f = 0; f < truth.FrameCount; f++)
            {
                truthPose.SetFromMotion(truth, f);
                for (int e = 0; e < estimators.Count; e++)
                {
                    var estimator = estimators[e];
                    estimator.Step(recording.Frames[f]);
                    var p = estimator.Pose;
                    if (Skeleton == EvaluationSkeleton.Performer && !ReferenceEquals(p.Skeleton, truth.Skeleton))
                    {
                        reposed.RootPosition = p.RootPosition;
                        p.LocalRotations.CopyTo(reposed.LocalRotations, 0);
                        reposed.ComputeGlobals();
                        p = reposed;
                    }
                    foreach (var a in accumulators[e])
                        a.Add(p.GlobalPositions, p.LocalRotations, truthPose.GlobalPositions, truthPose.LocalRotations);
                    var footContacts = estimator is IFootContactEstimator c ? c.Contacts : default;
                    var frameLabels = labels.AsSpan(f * FootContactLabels.JointCount, FootContactLabels.JointCount);
                    foreach (var a in contacts[e])
                        a.Add(p.GlobalPositions, truthPose.GlobalPositions, frameLabels, footContacts);
                }
            }
            for (int e = 0; e < estimators.Count; e++)
            {
                foreach (var a in accumulators[e]) a.EndMotion();
                foreach (var a in contacts[e]) a.EndMotion();
            }
        }

        static string FolderName(string folder) =>
            Path.GetFileName(Path.TrimEndingDirectorySeparator(Path.GetFullPath(folder)));
    }
}
