using System;

namespace TemporalIK.Tools.Alignment
{
    /// <summary>
    /// A vertical track on an even grid (start + i / rate), with the samples that have no value (lost tracking, a gap
    /// too long to interpolate) marked invalid. Values have their mean taken off, which keeps the correlation sums
    /// precise.
    /// </summary>
    internal sealed class UniformTrack
    {
        UniformTrack(double start, double rate, double[] values, bool[] valid)
        {
            Start = start;
            Rate = rate;
            Values = values;
            Valid = valid;
        }

        public double Start { get; }

        public double Rate { get; }

        public double[] Values { get; }

        public bool[] Valid { get; }

        public int Count => Values.Length;

        public double TimeOf(int index) => Start + index / Rate;

        /// <summary>
        /// Linear interpolation of irregular samples (times increasing) at <paramref name="count"/> grid times; a grid
        /// time between two samples further apart than <paramref name="maxGap"/>, next to an invalid sample or outside
        /// the samples is invalid.
        /// </summary>
        public static UniformTrack Resample(double[] times, double[] values, bool[] valid, double start, double rate,
            int count, double maxGap)
        {
            var v = new double[count];
            var ok = new bool[count];
            int j = 0;
            double sum = 0;
            int n = 0;
            for (int i = 0; i < count; i++)
            {
                double t = start + i / rate;
                while (j + 1 < times.Length && times[j + 1] < t) j++;
                if (j + 1 >= times.Length)
                {
                    // At or past the last sample: only the last sample's own time counts.
                    if (times.Length > 0 && Math.Abs(times[times.Length - 1] - t) < 1e-9 && valid[times.Length - 1])
                    {
                        v[i] = values[times.Length - 1];
                        ok[i] = true;
                    }
                }
                else if (t >= times[j] && valid[j] && valid[j + 1] && times[j + 1] - times[j] <= maxGap)
                {
                    double w = (t - times[j]) / (times[j + 1] - times[j]);
                    v[i] = values[j] + w * (values[j + 1] - values[j]);
                    ok[i] = true;
                }
                if (ok[i])
                {
                    sum += v[i];
                    n++;
                }
            }
            double mean = n > 0 ? sum / n : 0;
            for (int i = 0; i < count; i++) v[i] = ok[i] ? v[i] - mean : 0;
            return new UniformTrack(start, rate, v, ok);
        }

        /// <summary>The track at any time, linear between grid samples; false outside it or next to an invalid
        /// one.</summary>
        public bool TryAt(double time, out double value)
        {
            double u = (time - Start) * Rate;
            int i = (int)Math.Floor(u);
            value = 0;
            if (i < 0 || i >= Count) return false;
            if (i == Count - 1)
            {
                if (u - i > 1e-9 || !Valid[i]) return false;
                value = Values[i];
                return true;
            }
            if (!Valid[i] || !Valid[i + 1]) return false;
            double w = u - i;
            value = Values[i] + w * (Values[i + 1] - Values[i]);
            return true;
        }

        /// <summary>Standard deviation of the valid values in [a, b), and how many there are.</summary>
        public double Spread(int a, int b, out int n)
        {
            double sum = 0, sum2 = 0;
            n = 0;
            for (int i = Math.Max(0, a); i < Math.Min(b, Count); i++)
            {
                if (!Valid[i]) continue;
                sum += Values[i];
                sum2 += Values[i] * Values[i];
                n++;
            }
            if (n < 2) return 0;
            double mean = sum / n;
            return Math.Sqrt(Math.Max(0, sum2 / n - mean * mean));
        }
    }
}
