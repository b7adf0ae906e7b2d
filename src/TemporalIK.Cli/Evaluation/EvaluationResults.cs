using System.Collections.Generic;
using TemporalIK.Core.Evaluation;

namespace TemporalIK.Cli.Evaluation
{
    /// <summary>Accumulated figures per estimator: over everything, per folder and per motion.</summary>
    public sealed class EvaluationResults
    {
        readonly Dictionary<string, Group> m_Folders = new Dictionary<string, Group>();
        readonly double m_FrameRate;

        public EvaluationResults(IReadOnlyList<string> estimators, double frameRate)
        {
            Estimators = estimators;
            m_FrameRate = frameRate;
            Overall = new Group("all", this);
        }

        public IReadOnlyList<string> Estimators { get; }

        public double FrameRate => m_FrameRate;

        public Group Overall { get; }

        public List<Group> Folders { get; } = new List<Group>();

        public List<Motion> Motions { get; } = new List<Motion>();

        public Group Folder(string name)
        {
            if (!m_Folders.TryGetValue(name, out var g))
            {
                g = new Group(name, this);
                m_Folders.Add(name, g);
                Folders.Add(g);
            }
            return g;
        }

        public Motion AddMotion(string folder, string name, int frames, float bodySize)
        {
            var m = new Motion(folder, name, frames, bodySize, this);
            Motions.Add(m);
            return m;
        }

        PoseErrorAccumulator[] NewAccumulators()
        {
            var a = new PoseErrorAccumulator[Estimators.Count];
            for (int i = 0; i < a.Length; i++) a[i] = new PoseErrorAccumulator(m_FrameRate);
            return a;
        }

        public sealed class Group
        {
            internal Group(string name, EvaluationResults owner)
            {
                Name = name;
                Accumulators = owner.NewAccumulators();
            }

            public string Name { get; }

            public PoseErrorAccumulator[] Accumulators { get; }
        }

        public sealed class Motion
        {
            internal Motion(string folder, string name, int frames, float bodySize, EvaluationResults owner)
            {
                FolderName = folder;
                Name = name;
                Frames = frames;
                BodySize = bodySize;
                Accumulators = owner.NewAccumulators();
            }

            public string FolderName { get; }

            public string Name { get; }

            public int Frames { get; }

            public float BodySize { get; }

            public PoseErrorAccumulator[] Accumulators { get; }
        }
    }
}
