using System;
using System.IO;
using BenchmarkDotNet.Attributes;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Upgrade;

namespace Polimi.ShaderEvo.Bench
{
    /// <summary>
    /// One 128x128 sphere tile of the software preview, compiled once (as the editor and breeding use
    /// it) on one thread and on every core, against the straightforward interpretation (the graph read
    /// again for every quad) on one thread. Seeds: a small, the median and the largest corpus shader graph.
    /// </summary>
    [MemoryDiagnoser]
    public class PreviewBenchmarks
    {
        private PreviewRenderer renderer = null!;
        private PreviewRenderer interpreter = null!;
        private readonly PreviewSettings oneThread = new PreviewSettings { Size = 128, Threads = 1 };
        private readonly PreviewSettings allThreads = new PreviewSettings { Size = 128, Threads = 0 };

        /// <summary>Corpus seed, relative to <c>shared/corpus/files</c>.</summary>
        [Params(
            "github-daniel-ilett-shader-graph-basics-2022-3/FresnelHighlight.shadergraph",
            "github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph",
            "github-KhronosGroup-UnityGLTF/PBRGraph.shadergraph")]
        public string Seed { get; set; } = "";

        /// <summary>The graph compiled for both renderers.</summary>
        [GlobalSetup]
        public void Setup()
        {
            GraphDocument document = LegacyUpgrader.LoadMultiJson(Path.Combine(DocumentBenchmarks.FindCorpus(), Seed));
            renderer = new PreviewRenderer(document);
            interpreter = new PreviewRenderer(document) { Interpreted = true };
        }

        /// <summary>The floor: the graph read again for every quad, one thread.</summary>
        [Benchmark(Baseline = true)]
        public int InterpretedOneThread() => interpreter.Render(oneThread).Width;

        /// <summary>The compiled program, one thread.</summary>
        [Benchmark]
        public int CompiledOneThread() => renderer.Render(oneThread).Width;

        /// <summary>The compiled program, every core.</summary>
        [Benchmark]
        public int CompiledAllThreads() => renderer.Render(allThreads).Width;
    }
}
