using System.CommandLine;
using System.Globalization;
using TemporalIK.Cli.Commands;

namespace TemporalIK.Cli
{
    /// <summary>Entry point of the <c>temporalik</c> tool: one command group per file under Commands/.</summary>
    public static class Program
    {
        public static int Main(string[] args)
        {
            CultureInfo.DefaultThreadCurrentCulture = CultureInfo.InvariantCulture;
            CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
            return BuildRoot().Parse(args).Invoke();
        }

        public static RootCommand BuildRoot()
        {
            var root = new RootCommand("Temporal IK: full-body poses from head and hand tracking, headless.");
            root.Subcommands.Add(BvhCommands.Create());
            root.Subcommands.Add(BenchCommand.Create());
            root.Subcommands.Add(DatasetCommands.Create());
            root.Subcommands.Add(SynthCommand.Create());
            root.Subcommands.Add(PredictCommand.Create());
            root.Subcommands.Add(EvalCommand.Create());
            root.Subcommands.Add(RenderCommand.Create());
            root.Subcommands.Add(DemoCommand.Create());
            return root;
        }
    }
}
