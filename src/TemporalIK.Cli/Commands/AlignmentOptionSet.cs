using System.CommandLine;
using TemporalIK.Tools.Alignment;

namespace TemporalIK.Cli.Commands
{
    /// <summary>The alignment options <c>align</c> and <c>offsets</c> share.</summary>
    public sealed class AlignmentOptionSet
    {
        readonly Option<double> m_Rate = new Option<double>("--rate")
        {
            Description = "Common rate of the fine correlation, Hz.", DefaultValueFactory = _ => 600,
        };

        readonly Option<double> m_MaxLag = new Option<double>("--max-lag")
        {
            Description = "Largest distance of the lag searched from the expected one, seconds.",
            DefaultValueFactory = _ => 10,
        };

        readonly Option<double> m_ExpectedStart = new Option<double>("--expected-start")
        {
            Description = "Where the recording's first sample is expected on the take's clock, seconds after its " +
                          "first frame (default 0: started together).",
        };

        readonly Option<double> m_Chunk = new Option<double>("--chunk")
        {
            Description = "Length of the chunks the clock model is fitted to, seconds.",
            DefaultValueFactory = _ => 10,
        };

        readonly Option<double> m_MinPeak = new Option<double>("--min-peak")
        {
            Description = "Least correlation peak of a chunk used for the clock model.",
            DefaultValueFactory = _ => 0.5,
        };

        /// <summary>Adds the options to <paramref name="command"/>.</summary>
        public void AddTo(Command command)
        {
            command.Options.Add(m_Rate);
            command.Options.Add(m_MaxLag);
            command.Options.Add(m_ExpectedStart);
            command.Options.Add(m_Chunk);
            command.Options.Add(m_MinPeak);
        }

        /// <summary>The options as parsed.</summary>
        public AlignmentOptions Read(ParseResult parse)
        {
            var options = new AlignmentOptions
            {
                Rate = parse.GetValue(m_Rate),
                MaxLag = parse.GetValue(m_MaxLag),
                ExpectedStart = parse.GetValue(m_ExpectedStart),
                Chunk = parse.GetValue(m_Chunk),
                MinPeak = parse.GetValue(m_MinPeak),
            };
            options.Validate();
            return options;
        }
    }
}
