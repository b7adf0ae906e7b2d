using BenchmarkDotNet.Running;

namespace TemporalIK.Benchmarks
{
    public static class Program
    {
        public static void Main(string[] args)
        {
            // Quick modes that need no BenchmarkDotNet run: "bvh-throughput [rounds] [folder]".
            if (args.Length > 0 && args[0] == "bvh-throughput")
            {
                Bvh.BvhThroughput.Run(args[1..]);
                return;
            }
            BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args);
        }
    }
}
