#nullable enable
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Genome
{
    /// <summary>The forest of block subtrees and its topology queries, on the shipped seed and on real graphs.</summary>
    [TestFixture]
    public sealed class GenomeViewTests
    {
        private static GraphDocument Seed() =>
            GraphDocument.Load(Corpus.SeedGraph);

        [Test]
        public void TheSeedsNoiseFeedsTwoBlocks()
        {
            var document = Seed();
            var genome = new GenomeView(document);
            var noise = document.Nodes.Single(n => n.ShortTypeName == "GradientNoiseNode");
            var baseColor = genome.Block("SurfaceDescription.BaseColor")!;
            var smoothness = genome.Block("SurfaceDescription.Smoothness")!;
            Assert.That(genome.Subtree(baseColor).Select(n => n.ShortTypeName).OrderBy(t => t), Is.EqualTo(new[] { "ColorNode", "ColorNode", "GradientNoiseNode", "LerpNode" }));
            Assert.That(genome.Subtree(smoothness).Select(n => n.ShortTypeName), Is.EquivalentTo(new[] { "GradientNoiseNode", "OneMinusNode" }));
            Assert.That(genome.SharedNodes, Is.EqualTo(new[] { noise }));
            Assert.That(genome.BlocksFedBy(noise).Select(b => b.Name), Is.EquivalentTo(new[] { "SurfaceDescription.BaseColor", "SurfaceDescription.Smoothness" }));
            Assert.That(genome.EffectiveStage(noise), Is.EqualTo(StageCapability.Fragment));
            Assert.That(genome.Subtree(genome.Block("VertexDescription.Position")!), Is.Empty);
            Assert.That(genome.OpenInputs(baseColor).Select(s => (s.Node.ShortTypeName, s.SlotId)), Is.EquivalentTo(new[] { ("GradientNoiseNode", 0), ("GradientNoiseNode", 1) }));
            Assert.That(genome.Blocks.First().Name, Is.EqualTo("VertexDescription.Position"));
        }

        [Test]
        public void LeavesAreTheConstantsWithTheirRanges()
        {
            var document = Seed();
            var genome = new GenomeView(document);
            var leaves = genome.Leaves(genome.Block("SurfaceDescription.BaseColor")!);
            Assert.That(leaves.Count(l => l.Key == "color"), Is.EqualTo(2), "the two Color nodes");
            Assert.That(leaves.Where(l => l.Key == "color").All(l => l.Low == 0 && l.High == 1 && !l.Relative), Is.True);
            var scale = leaves.Single(l => l.Description.EndsWith(" Scale"));
            Assert.That(scale.Relative, Is.True, "a noise scale has no natural bound");
            Assert.That(leaves.Any(l => l.Description.EndsWith(" UV")), Is.False, "an unconnected UV input reads the mesh: not a constant");
            var metallic = genome.Leaves(genome.Block("SurfaceDescription.Metallic")!).Single();
            Assert.That((metallic.Description, metallic.Low, metallic.High), Is.EqualTo(("block SurfaceDescription.Metallic", 0.0, 1.0)));
        }

        [Test]
        public void ANodeFeedingBothStagesIsInBoth()
        {
            var document = Seed();
            var time = NodeFactory.Create(document, NodeCatalog.Default.Find("UnityEditor.ShaderGraph.TimeNode")!, -900, -300);
            var multiply = NodeFactory.Create(document, NodeCatalog.Default.Find("UnityEditor.ShaderGraph.MultiplyNode")!, -500, -300);
            document.Connect(time.FindSlot(0)!, multiply.FindSlot(0)!);
            document.Connect(multiply.FindSlot(2)!, document.OutputBlocks.First(b => b.Name == "VertexDescription.Position").Slot);
            document.Connect(time.FindSlot(1)!, document.OutputBlocks.First(b => b.Name == "SurfaceDescription.Metallic").Slot);
            var genome = new GenomeView(document);
            Assert.That(genome.EffectiveStage(multiply), Is.EqualTo(StageCapability.Vertex));
            Assert.That(genome.EffectiveStage(time), Is.EqualTo(StageCapability.All));
            Assert.That(genome.Upstream(multiply), Is.EqualTo(new[] { time }));
            Assert.That(genome.Downstream(time).Where(n => n.Kind == NodeKind.Block).Select(n => n.BlockDescriptor), Is.EquivalentTo(new[] { "VertexDescription.Position", "SurfaceDescription.Metallic" }));
        }

        [TestCase("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph")]
        [TestCase("github-KhronosGroup-UnityGLTF/PBRGraph.shadergraph")]
        [TestCase("github-Tuanjie-Technologies-shadergraph-sample-project-2025/SSAO.shadergraph")]
        public void SubtreesAreExactlyTheNodesThatReachTheBlockSourcesFirst(string relative)
        {
            var document = GraphDocument.Load(Corpus.PathOf(relative));
            var genome = new GenomeView(document);
            foreach (var block in genome.Blocks)
            {
                var subtree = genome.Subtree(block);
                // Independent fixed point: a node is in the subtree iff one of its outputs feeds the block or a subtree node.
                var reaching = new HashSet<string> { block.Node.Id };
                bool grew = true;
                while (grew)
                {
                    grew = false;
                    foreach (var edge in document.Edges)
                        if (reaching.Contains(edge.Input.NodeId) && reaching.Add(edge.Output.NodeId)) grew = true;
                }
                reaching.Remove(block.Node.Id);
                Assert.That(subtree.Select(n => n.Id), Is.EquivalentTo(reaching), block.Name);
                var position = subtree.Select((n, i) => (n.Id, i)).ToDictionary(p => p.Id, p => p.i);
                foreach (var edge in document.Edges)
                    if (position.TryGetValue(edge.Output.NodeId, out int a) && position.TryGetValue(edge.Input.NodeId, out int b))
                        Assert.That(a, Is.LessThan(b), $"{block.Name}: {edge} goes from a later node to an earlier one");
            }
        }

        [Test]
        public void LegacyGraphsAreUpgradedFirst()
        {
            var legacy = GraphDocument.Load(Corpus.PathOf("github-gamedevbill-Tutorials/CartFire.shadergraph"));
            Assert.That(() => new GenomeView(legacy), Throws.ArgumentException.With.Message.Contains("upgrade"));
        }
    }
}
