using System;
using System.Collections.Generic;
using TemporalIK.Core.PostProcessing;

namespace TemporalIK.Cli.Evaluation
{
    /// <summary>
    /// The <c>--post</c> list of <c>temporalik eval</c>: comma-separated configurations, each a '+'-joined set of stages
    /// (<c>smooth</c>, <c>pin</c> = head and hands, <c>head</c>, <c>hands</c>, <c>ground</c>, <c>seated</c> = upper body
    /// mode), or <c>all</c> (every stage), or <c>none</c> (the network alone).
    /// </summary>
    public static class PostProcessingConfigurations
    {
        /// <summary>The stage names <see cref="Parse"/> accepts.</summary>
        public const string Stages = "none, smooth, pin, head, hands, ground, seated, all";

        /// <summary>One entry per configuration: its name as given, and its settings (null for <c>none</c>).</summary>
        public static List<(string name, PoseProcessorSettings? settings)> Parse(string list, PoseProcessorSettings defaults)
        {
            var result = new List<(string, PoseProcessorSettings?)>();
            if (string.IsNullOrWhiteSpace(list)) return result;
            foreach (var raw in list.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
            {
                var name = raw.ToLowerInvariant();
                if (name == "none")
                {
                    result.Add((name, null));
                    continue;
                }
                var s = defaults;
                s.Smoothing = s.PinHead = s.PinHands = s.Grounding = false;
                foreach (var stage in name.Split('+', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
                {
                    switch (stage)
                    {
                        case "smooth": s.Smoothing = true; break;
                        case "pin": s.PinHead = s.PinHands = true; break;
                        case "head": s.PinHead = true; break;
                        case "hands": s.PinHands = true; break;
                        case "ground": s.Grounding = true; break;
                        case "seated": s.BodyMode = BodyMode.UpperBody; break;
                        case "all": s.Smoothing = s.PinHead = s.PinHands = s.Grounding = true; break;
                        default:
                            throw new ArgumentException($"--post: unknown stage '{stage}' in '{raw}'; expected a comma-separated list of {Stages}, stages joined by '+'");
                    }
                }
                result.Add((name, s));
            }
            return result;
        }
    }
}
