#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Validation
{
    /// <summary>The rules an operator asks before adding an edge, on a real URP Lit graph.</summary>
    [TestFixture]
    public sealed class ConnectionRulesTests
    {
        private GraphDocument document = null!;

        [SetUp]
        public void Load() => document = GraphDocument.Load(Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph"));

        private GraphNode First(string type) => document.Nodes.First(n => n.ShortTypeName == type);

        private GraphSlot Out(GraphNode node) => node.Slots.First(s => s.Direction == SlotDirection.Output);

        private GraphSlot Block(string name) => document.OutputBlocks.First(b => b.Name == name).Slot;

        [Test]
        public void AllowsACompatibleEdge()
        {
            Assert.That(ConnectionRules.WhyNot(document, Out(First("FresnelNode")), Block("SurfaceDescription.Smoothness")), Is.Null);
            Assert.That(ConnectionRules.CanConnect(document, Out(First("TimeNode")), Block("VertexDescription.Position")), Is.True);
        }

        [Test]
        public void RefusesIncompatibleTypes()
        {
            var texture = document.Nodes.First(n => n.Kind == NodeKind.Property && n.Slots[0].TypeName.EndsWith("Texture2DMaterialSlot"));
            Assert.That(ConnectionRules.WhyNot(document, texture.Slots[0], First("AddNode").FindSlot(0)!), Does.Contain("cannot accept Texture2D"));
        }

        [Test]
        public void RefusesFragmentOnlyChainsIntoVertexBlocks()
        {
            var sample = First("SampleTexture2DNode");
            Assert.That(ConnectionRules.WhyNot(document, sample.FindSlot(0)!, Block("VertexDescription.Position")), Does.Contain("fragment stage"));
            // Downstream too: an Add that feeds Base Color may take a texture sample, one feeding Position may not.
            var add = First("AddNode");
            Assert.That(ConnectionRules.CanConnect(document, sample.FindSlot(0)!, add.FindSlot(1)!), Is.True);
            document.Connect(add.FindSlot(2)!, Block("VertexDescription.Position"));
            Assert.That(ConnectionRules.WhyNot(document, sample.FindSlot(0)!, add.FindSlot(1)!), Does.Contain("fragment stage"));
        }

        [Test]
        public void RefusesCyclesDirectionsAndSelfEdges()
        {
            var edge = document.Edges.First(e => document.FindNode(e.Input.NodeId)!.Kind == NodeKind.Regular && document.FindNode(e.Output.NodeId)!.Kind == NodeKind.Regular);
            var downstream = document.FindNode(edge.Input.NodeId)!;
            var upstream = document.FindNode(edge.Output.NodeId)!;
            var upstreamInput = upstream.Slots.First(s => s.Direction == SlotDirection.Input);
            Assert.That(ConnectionRules.WhyNot(document, Out(downstream), upstreamInput), Does.Contain("cycle"));
            Assert.That(ConnectionRules.WhyNot(document, upstreamInput, downstream.Slots.First(s => s.Direction == SlotDirection.Input)), Does.Contain("is an input slot"));
            var add = First("AddNode");
            Assert.That(ConnectionRules.WhyNot(document, add.FindSlot(2)!, add.FindSlot(0)!), Does.Contain("itself"));
        }
    }
}
