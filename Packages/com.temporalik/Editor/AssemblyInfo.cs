using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("TemporalIK.Editor.Tests")]
