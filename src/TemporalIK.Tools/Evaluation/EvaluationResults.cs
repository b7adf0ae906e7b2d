using System.Collections.Generic;
using TemporalIK.Core.Evaluation;

namespace TemporalIK.Tools.Evaluation
{
    /// <summary>
    /// Accumulated figures per estimator: over everything, per folder and per motion. Each group holds one
    /// <see cref="PoseErrorAccumulator"/> and one <see cref="FootContactAccumulator"/> per estimator, in the order of
    /// <see cref="Estimators"/>.
    /// </summary>
    public sealed class EvaluationResults
    {
        readonly Dictionary<string, Group> m_Folders = new Dictionary<string, Group>();
        readonly double m_FrameRate;

        /// <summary>Empty results.</summary>
        /// <param name="estimators">The estimators' names.</param>
        /// <param name="frameRate">The rate they are stepped at, Hz.</param>
        public EvaluationResults(IReadOnlyList<string> estimators, double frameRate)
        {
            Estimators = estimators;
            m_FrameRate = frameRate;
            Overall = new Group("all", this);
        }

        /// <summary>The estimators' names, in the order of every group's accumulators.</summary>
        public IReadOnlyList<string> Estimators { get; }

        /// <summary>The rate the estimators were stepped at, Hz.</summary>
        public double FrameRate => m_FrameRate;

        /// <summary>Every motion of every folder, named "all".</summary>
        public Group Overall { get; }

        /// <summary>One group per folder, in the order they were first seen.</summary>
        public List<Group> Folders { get; } = new List<Group>();

        /// <summary>One entry per motion, in the order they were evaluated.</summary>
        public List<Motion> Motions { get; } = new List<Motion>();

        /// <summary>The group of the folder named <paramref name="name"/>, added when new.</summary>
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

        /// <summary>Adds a motion with fresh accumulators and returns it.</summary>
        /// <param name="folder">Name of the folder it is in.</param>
        /// <param name="name">Its file name.</param>
        /// <param name="frames">Its ticks at <see cref="FrameRate"/>.</param>
        /// <param name="bodySize">The performer's standing head height, metres.</param>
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

        FootContactAccumulator[] NewContactAccumulators()
        {
            var a = new FootContactAccumulator[Estimators.Count];
            for (int i = 0; i < a.Length; i++) a[i] = new FootContactAccumulator(m_FrameRate);
            return a;
        }

        /// <summary>The figures of several motions together: a folder, or everything.</summary>
        public sealed class Group
        {
            internal Group(string name, EvaluationResults owner)
            {
                Name = name;
                Accumulators = owner.NewAccumulators();
                Contacts = owner.NewContactAccumulators();
            }

            /// <summary>The folder's name, or "all".</summary>
            public string Name { get; }

            /// <summary>One accumulator per estimator.</summary>
            public PoseErrorAccumulator[] Accumulators { get; }

            /// <summary>One foot contact accumulator per estimator.</summary>
            public FootContactAccumulator[] Contacts { get; }
        }

        /// <summary>The figures of one motion.</summary>
        public sealed class Motion
        {
            internal Motion(string folder, string name, int frames, float bodySize, EvaluationResults owner)
            {
                FolderName = folder;
                Name = name;
                Frames = frames;
                BodySize = bodySize;
                Accumulators = owner.NewAccumulators();
                Contacts = owner.NewContactAccumulators();
            }

            /// <summary>Name of the folder the motion is in.</summary>
            public string FolderName { get; }

            /// <summary>The motion's file name.</summary>
            public string Name { get; }

            /// <summary>Ticks of the motion at the results' frame rate.</summary>
            public int Frames { get; }

            /// <summary>The performer's standing head height, metres.</summary>
            public float BodySize { get; }

            /// <summary>One accumulator per estimator.</summary>
            public PoseErrorAccumulator[] Accumulators { get; }

            /// <summary>One foot contact accumulator per estimator.</summary>
            public FootContactAccumulator[] Contacts { get; }
        }
    }
}
