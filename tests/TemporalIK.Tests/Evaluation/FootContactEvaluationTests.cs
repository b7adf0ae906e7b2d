using System.IO;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using TemporalIK.Core.Evaluation;
using TemporalIK.Core.Features;
using TemporalIK.Core.Kinematics;
using TemporalIK.Core.PostProcessing;
using TemporalIK.Core.Retargeting;
using TemporalIK.Core.Tracking;
using TemporalIK.Tests.Features;
using TemporalIK.Tests.Fixtures;
using TemporalIK.Tools.Evaluation;

namespace TemporalIK.Tests.Evaluation
{
    /// <summary>
    /// Foot contacts in the evaluation: estimators that report them (<see cref="IFootContactEstimator"/>) are scored
    /// against the mocap's labels; a post-processing row passes its source's contacts to the grounding and reports its
    /// foot locks.
    /// </summary>
    public class FootContactEvaluationTests
    {
        static string Samples => TestData.PackageFile(Path.Combine("Samples~", "Mocap Playback"));

        // An estimator standing still in its rest pose (toes on y = 0.02) that reports fixed contacts.
        sealed class StandingWithContacts : IPoseEstimator, IFootContactEstimator
        {
            public StandingWithContacts(string name, FootContacts contacts)
            {
                Name = name;
                Contacts = contacts;
                Pose = new CanonicalPose(CanonicalTestMotion.Skeleton());
            }

            public string Name { get; }

            public float BodySize { set { } }

            public CanonicalPose Pose { get; }

            public FootContacts Contacts { get; }

            public void Reset() { }

            public void Step(in TrackerFrame frame) { }

            public void Dispose() { }
        }

        static FootContacts All(float p) => new FootContacts
        {
            LeftHeel = p, LeftToe = p, RightHeel = p, RightToe = p, Known = true,
        };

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

        [Test]
        public void EstimatorsThatReportContactsAreScoredAgainstTheMocapsLabels()
        {
            using var always = new StandingWithContacts("always", All(1));
            using var never = new StandingWithContacts("never", All(0));
            using var unknown = new StandingWithContacts("unknown", default);
            var runner = new EvaluationRunner(50) { Skeleton = EvaluationSkeleton.Estimator };
            var results = runner.Run(new[] { Samples }, new IPoseEstimator[] { always, never, unknown });

            var a = results.Overall.Contacts[0].Summarize();
            Assert.That(a.TrueContactFraction, Is.InRange(0.05, 0.95), "the sample walk has both stance and swing");
            Assert.That(a.Recall, Is.EqualTo(1), "always planted finds every true contact");
            Assert.That(a.Precision, Is.EqualTo(a.TrueContactFraction).Within(1e-12), "and is right that often");
            var clip = Directory.GetFiles(Samples, "*.bvh").Single();
            int ticks = MotionResampler.Resample(CanonicalMotionLoader.Load(clip), 50).FrameCount;
            Assert.That(a.MeanContactSeconds, Is.EqualTo(ticks / 50.0).Within(1e-9), "one contact per foot, all along");
            var n = results.Overall.Contacts[1].Summarize();
            Assert.That(n.Recall, Is.EqualTo(0));
            Assert.That(n.Precision, Is.Null, "nothing said planted");
            var u = results.Overall.Contacts[2].Summarize();
            Assert.That(u.Recall, Is.Null);
            Assert.That(u.SkatingTruthCmPerS, Is.EqualTo(a.SkatingTruthCmPerS), "the mocap's skating is everyone's");
            Assert.That(u.SkatingCmPerS, Is.EqualTo(0).Within(1e-9), "a pose standing still does not skate");

            var json = EvaluationReport.Json(results)["folders"]["all"];
            Assert.That(json["always"]["contacts"]["recall"].GetValue<double>(), Is.EqualTo(1));
            Assert.That(json["unknown"]["contacts"]["recall"], Is.Null);
            Assert.That(json["unknown"]["contacts"]["skatingInContactTruthCmPerS"].GetValue<double>(),
                Is.EqualTo(u.SkatingTruthCmPerS));
            Assert.That(EvaluationReport.Markdown(results, "contacts"),
                Does.Contain("contact precision").And.Contain("| unknown | – | – |"));
        }

        [Test]
        public void APostProcessedRowPassesItsSourcesContactsToTheGroundingAndReportsItsLocks()
        {
            // Standing still on the floor: the height and speed test would lock both feet at once.
            using var never = new StandingWithContacts("never", All(0));
            using var always = new StandingWithContacts("always", All(1));
            using var unknown = new StandingWithContacts("unknown", default);
            var ground = PoseProcessorSettings.None;
            ground.Grounding = true;
            using var fromNever = new PostProcessedEstimator("never+ground", never, ground);
            using var fromAlways = new PostProcessedEstimator("always+ground", always, ground);
            using var fromUnknown = new PostProcessedEstimator("unknown+ground", unknown, ground);
            using var pinOnly = new PostProcessedEstimator("always+pin", always, PoseProcessorSettings.None);
            foreach (var e in new[] { fromNever, fromAlways, fromUnknown, pinOnly })
            {
                e.Reset();
                for (int f = 0; f < 5; f++) e.Step(Devices(never.Pose, f * 0.02));
            }
            Assert.That(fromNever.Processor.LeftFoot.InContact, Is.False, "the model says neither foot is planted");
            Assert.That(fromNever.Contacts, Is.EqualTo(All(0)));
            Assert.That(fromAlways.Processor.LeftFoot.HeelDown, Is.True, "the model's contacts decide");
            Assert.That(fromAlways.Contacts, Is.EqualTo(All(1)));
            Assert.That(fromUnknown.Processor.LeftFoot.InContact, Is.True, "no contacts: the height and speed test");
            Assert.That(fromUnknown.Contacts, Is.EqualTo(All(1)), "its locks are the row's contacts");
            Assert.That(pinOnly.Contacts, Is.EqualTo(All(1)), "without grounding: the source's contacts");
        }
    }
}
