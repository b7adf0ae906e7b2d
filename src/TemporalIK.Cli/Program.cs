using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using Spectre.Console;
using TemporalIK.Cli.Commands;
using TemporalIK.Core.Calibration;
using TemporalIK.Inference;

namespace TemporalIK.Cli
{
    /// <summary>Entry point of the <c>temporalik</c> tool: one command group per file under Commands/.</summary>
    public static class Program
    {
        public static int Main(string[] args)
        {
            CultureInfo.DefaultThreadCurrentCulture = CultureInfo.InvariantCulture;
            CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
            try
            {
                NativeOnnxRuntime.UseLibraryFromEnvironment();
            }
            catch (Exception e) when (IsInputError(e) || e is DllNotFoundException || e is BadImageFormatException)
            {
                Console.Error.WriteLine("error: " + e.Message);
                return 2;
            }
            return Run(args, Console.Error);
        }

        /// <summary>
        /// Runs a command line. Bad input (a missing or unreadable file, malformed BVH, CSV or JSON, a model the
        /// runtime refuses, an invalid argument) ends with one line naming it on <paramref name="errors"/> and exit
        /// code 2, not a stack trace; anything else is a bug and keeps its stack trace.
        /// </summary>
        public static int Run(string[] args, TextWriter errors) => Run(args, Console.Out, errors);

        /// <summary>
        /// Runs a command line as <see cref="Run(string[], TextWriter)"/> does, with what commands print (lines and
        /// tables, through <see cref="CommandConsole"/>) going to <paramref name="output"/>.
        /// </summary>
        public static int Run(string[] args, TextWriter output, TextWriter errors)
        {
            var previous = AnsiConsole.Console;
            AnsiConsole.Console = CommandConsole.Create(output);
            try
            {
                var configuration = new InvocationConfiguration
                {
                    EnableDefaultExceptionHandler = false,
                    Output = output,
                };
                return BuildRoot().Parse(args).Invoke(configuration);
            }
            catch (Exception e) when (IsInputError(e))
            {
                errors.WriteLine("error: " + e.Message);
                return 2;
            }
            finally
            {
                AnsiConsole.Console = previous;
            }
        }

        static bool IsInputError(Exception e) =>
            e is IOException || e is UnauthorizedAccessException || e is FormatException || e is ArgumentException
            || e is ModelException || e is CalibrationException || e is InvalidDataException
            || e is Hid.HidLibraryException;

        public static RootCommand BuildRoot()
        {
            var root = new RootCommand("Temporal IK: full-body poses from head and hand tracking, headless.");
            root.Subcommands.Add(BvhCommands.Create());
            root.Subcommands.Add(BenchCommand.Create());
            root.Subcommands.Add(DatasetCommands.Create());
            root.Subcommands.Add(SynthCommand.Create());
            root.Subcommands.Add(PredictCommand.Create());
            root.Subcommands.Add(EvalCommand.Create());
            root.Subcommands.Add(GateCommand.Create());
            root.Subcommands.Add(ModelCommands.Create());
            root.Subcommands.Add(RenderCommand.Create());
            root.Subcommands.Add(DemoCommand.Create());
            root.Subcommands.Add(HidCommands.Create());
            root.Subcommands.Add(AlignCommand.Create());
            root.Subcommands.Add(OffsetsCommand.Create());
            return root;
        }
    }
}
