using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("TemporalIK.Inference")]
[assembly: InternalsVisibleTo("TemporalIK.Unity")]
[assembly: InternalsVisibleTo("TemporalIK.Editor")]
[assembly: InternalsVisibleTo("TemporalIK.Tests")]
[assembly: InternalsVisibleTo("TemporalIK.Editor.Tests")]
