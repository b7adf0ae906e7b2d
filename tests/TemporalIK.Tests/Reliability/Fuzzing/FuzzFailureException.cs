using System;

namespace TemporalIK.Tests.Reliability.Fuzzing
{
    /// <summary>A fuzz target's verdict that an input broke a reader's contract (not a domain refusal).</summary>
    public sealed class FuzzFailureException : Exception
    {
        public FuzzFailureException(string message, Exception inner) : base(message, inner)
        {
        }
    }
}
