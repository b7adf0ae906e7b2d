using System.CommandLine;

namespace TemporalIK.Cli.Commands
{
    /// <summary><c>temporalik bvh ...</c>: inspect, convert and export positions of BVH files.</summary>
    public static class BvhCommands
    {
        public static Command Create()
        {
            var bvh = new Command("bvh", "Inspect and convert BVH motion capture files.");
            return bvh;
        }
    }
}
