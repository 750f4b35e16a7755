using System;
using System.IO;
using System.Linq;
using BenchmarkDotNet.Attributes;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Refine;

namespace Polimi.ShaderEvo.Bench
{
    /// <summary>
    /// One refine round, as <c>shaderevo refine DIR --pick N</c> and the window's Pick take it: the preference model refitted to
    /// every pick so far and the next line searched (<see cref="RefineState.Pick"/>), then the strip's five variants made as graphs
    /// (<see cref="ConstantBox.At"/>); after the first pick and after the tenth. Seeds: a small, the median and the largest corpus
    /// shader graph; the floor is reading the seed from bytes in the same run.
    /// </summary>
    [MemoryDiagnoser]
    public class RefineBenchmarks
    {
        private byte[] bytes = Array.Empty<byte>();
        private ConstantBox box = null!;
        private RefineState before = null!;
        private int pick;

        /// <summary>Corpus seed, relative to <c>shared/corpus/files</c>.</summary>
        [Params(
            "github-daniel-ilett-shader-graph-basics-2022-3/FresnelHighlight.shadergraph",
            "github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph",
            "github-KhronosGroup-UnityGLTF/PBRGraph.shadergraph")]
        public string Seed { get; set; } = "";

        /// <summary>The pick measured: the first, or the tenth (the model then holds ten strips' preferences).</summary>
        [Params(1, 10)]
        public int Round { get; set; }

        /// <summary>The seed's box and a refine with <see cref="Round"/> − 1 picks made by a user aiming at a hidden point.</summary>
        [GlobalSetup]
        public void Setup()
        {
            string path = Path.Combine(DocumentBenchmarks.FindCorpus(), Seed);
            bytes = File.ReadAllBytes(path);
            box = ConstantBox.Of(GraphDocument.FromBytes(bytes, path), BlockLocks.None);
            var random = new Random(5);
            var hidden = box.Origin.Select(_ => random.NextDouble()).ToArray();
            int Nearest(RefineState state) => Enumerable.Range(0, state.StripSize)
                .OrderBy(k => state.Current.Points[k].Zip(hidden, (a, b) => (a - b) * (a - b)).Sum()).First() + 1;
            before = RefineState.Start(1, box.Origin, SequentialLineSearch.DefaultStripSize, 3);
            for (int i = 1; i < Round; i++) before = before.Pick(Nearest(before));
            pick = Nearest(before);
            Console.WriteLine($"// {Seed}: {box.Dimensions} constants");
        }

        /// <summary>The floor: reading the seed.</summary>
        [Benchmark(Baseline = true)]
        public int ReadSeed() => GraphDocument.FromBytes(bytes, Seed).Nodes.Count;

        /// <summary>The model refitted and the next strip's line searched.</summary>
        [Benchmark]
        public int PickAndNextLine() => before.Pick(pick).Rounds.Count;

        /// <summary>A whole round: the pick, and the next strip's variants made as graphs.</summary>
        [Benchmark]
        public int RefineRound()
        {
            var next = before.Pick(pick);
            return next.Current.Points.Sum(p => box.At(p).Nodes.Count);
        }
    }
}
