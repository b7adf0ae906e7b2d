using System;
using System.Globalization;

namespace TemporalIK.Cli.Commands
{
    /// <summary>
    /// Option values written as two numbers with a colon between: MIN:MAX ranges, X:Z moves, AT:SECONDS.
    /// </summary>
    static class ColonPair
    {
        /// <summary>
        /// The two numbers of <paramref name="text"/>, or an error naming the option and what it expects.
        /// </summary>
        public static (double First, double Second) Parse(string text, string option, string expected)
        {
            var parts = text.Split(':');
            if (parts.Length != 2
                || !double.TryParse(parts[0], NumberStyles.Float, CultureInfo.InvariantCulture, out double a)
                || !double.TryParse(parts[1], NumberStyles.Float, CultureInfo.InvariantCulture, out double b))
                throw new ArgumentException($"{option} expects {expected}, found '{text}'");
            return (a, b);
        }
    }
}
