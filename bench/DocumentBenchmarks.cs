using System;
using System.IO;
using BenchmarkDotNet.Attributes;
using Newtonsoft.Json;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Bench
{
    /// <summary>
    /// Reading a file into the model and writing it back, against the floor: a raw Newtonsoft
    /// token pass over the same bytes. Files: the smallest, the median and the largest of the
    /// corpus by size, plus the largest legacy file (whose nested JSON the model parses too).
    /// </summary>
    [MemoryDiagnoser]
    public class DocumentBenchmarks
    {
        private byte[] bytes = Array.Empty<byte>();
        private GraphDocument document = null!;

        /// <summary>Corpus file, relative to <c>shared/corpus/files</c>.</summary>
        [Params(
            "github-RadonRaph-ShaderGraphLighting/EnvironmentReflection.shadersubgraph",
            "github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph",
            "github-KhronosGroup-UnityGLTF/PBRGraph.shadergraph",
            "github-alindmanUnity-ShaderGraph-FeatureDemo-2018-2/ComplexVegetation.ShaderGraph")]
        public string File { get; set; } = "";

        /// <summary>Loads the bytes and a parsed document once.</summary>
        [GlobalSetup]
        public void Setup()
        {
            bytes = System.IO.File.ReadAllBytes(Path.Combine(FindCorpus(), File));
            document = GraphDocument.FromBytes(bytes, File);
        }

        /// <summary>The floor: every token of the same bytes through Newtonsoft's JsonTextReader.</summary>
        [Benchmark(Baseline = true)]
        public int RawTokenPass()
        {
            int tokens = 0;
            using var reader = new JsonTextReader(new StreamReader(new MemoryStream(bytes))) { SupportMultipleContent = true, DateParseHandling = DateParseHandling.None };
            while (reader.Read()) tokens++;
            return tokens;
        }

        /// <summary>Bytes to the full model (nested legacy JSON included).</summary>
        [Benchmark]
        public int Read() => GraphDocument.FromBytes(bytes, File).Nodes.Count;

        /// <summary>The model back to bytes.</summary>
        [Benchmark]
        public int Write() => document.ToBytes().Length;

        internal static string FindCorpus()
        {
            for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            {
                string candidate = Path.Combine(dir.FullName, "shared", "corpus", "files");
                if (Directory.Exists(candidate)) return candidate;
            }
            throw new DirectoryNotFoundException("shared/corpus/files was not found above " + AppContext.BaseDirectory);
        }
    }
}
