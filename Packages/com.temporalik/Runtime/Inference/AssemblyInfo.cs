using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("TemporalIK.Tests")]
[assembly: InternalsVisibleTo("TemporalIK.Fuzz")]
// The data set builder encodes aligned recordings exactly as offline prediction reads them (RecordingCursor).
[assembly: InternalsVisibleTo("TemporalIK.Tools")]
