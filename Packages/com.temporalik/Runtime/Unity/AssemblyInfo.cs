using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("TemporalIK.Editor")]
[assembly: InternalsVisibleTo("TemporalIK.Editor.Tests")]
