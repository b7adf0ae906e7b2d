using System;

namespace TemporalIK.Core.Bvh
{
    /// <summary>
    /// A BVH file that cannot be read as written. The message names the file, the 1-based line and column,
    /// what was found and what was expected.
    /// </summary>
    public sealed class BvhException : FormatException
    {
        public BvhException(string source, int line, int column, string found, string expected)
            : base($"{source}({line},{column}): expected {expected}, found {found}")
        {
            Source = source;
            Line = line;
            Column = column;
            Found = found;
            Expected = expected;
        }

        public new string Source { get; }

        public int Line { get; }

        public int Column { get; }

        public string Found { get; }

        public string Expected { get; }
    }
}
