using NUnit.Framework;
using TemporalIK.Core.Kinematics;

namespace TemporalIK.Tests.Kinematics
{
    public class LinearSystemTests
    {
        [Test]
        public void ASystemThatNeedsPivoting_IsSolved()
        {
            // The first pivot is zero: only a row swap solves it.
            var a = new double[,] { { 0, 2, 1 }, { 1, 1, 0 }, { 2, 0, 3 } };
            var b = new double[] { 5, 3, 11 }; // 2y + z = 5, x + y = 3, 2x + 3z = 11
            Assert.That(LinearSystem.TrySolve(a, b, 0, out var x), Is.True);
            Assert.That(x[0], Is.EqualTo(1.75).Within(1e-12));
            Assert.That(x[1], Is.EqualTo(1.25).Within(1e-12));
            Assert.That(x[2], Is.EqualTo(2.5).Within(1e-12));
        }

        [Test]
        public void ASingularSystem_IsReported_AndANearlySingularOneOnlyWithATolerance()
        {
            Assert.That(LinearSystem.TrySolve(new double[,] { { 1, 2 }, { 2, 4 } }, new double[] { 1, 2 }, 0,
                out var none), Is.False);
            Assert.That(none, Is.Null);
            var nearly = new double[,] { { 1, 2 }, { 2, 4 + 1e-12 } };
            Assert.That(LinearSystem.TrySolve((double[,])nearly.Clone(), new double[] { 1, 2 }, 0, out _), Is.True);
            Assert.That(LinearSystem.TrySolve(nearly, new double[] { 1, 2 }, 1e-9, out _), Is.False);
        }
    }
}
