#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Validation
{
    /// <summary>
    /// One fault at a time seeded into a real, valid graph (URP Lit "Hologram"); each is caught as an
    /// error naming the object, and the untouched graph validates clean.
    /// </summary>
    [TestFixture]
    public sealed class SeededFaultTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";
        private static readonly GraphValidator Validator = new GraphValidator(NodeCatalog.Default);

        // Saved by Unity 2022.3 (Shader Graph 14), where slots that differ from the node's code are errors.
        private const string IntersectionGlow = "github-daniel-ilett-shader-graph-basics-2022-3/IntersectionGlow.shadergraph";

        private static GraphDocument Load(string seed = Hologram) => GraphDocument.Load(Corpus.PathOf(seed));

        private static GraphDocument Reread(GraphDocument document) => GraphDocument.Parse(document.ToText(), document.FilePath);

        private static GraphDiagnostic SingleError(GraphDocument document, string containing)
        {
            var errors = Validator.Validate(document).Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
            Assert.That(errors, Is.Not.Empty, "the seeded fault is caught");
            var match = errors.Where(e => e.Message.Contains(containing)).ToList();
            Assert.That(match, Is.Not.Empty, $"an error mentions \"{containing}\"; found: " + string.Join(" | ", errors));
            return match[0];
        }

        private static GraphNode First(GraphDocument document, string shortType) => document.Nodes.First(n => n.ShortTypeName == shortType);

        private static OutputBlock Block(GraphDocument document, string descriptor) => document.OutputBlocks.First(b => b.Name == descriptor);

        /// <summary>Adds an edge by editing the JSON directly, bypassing the checks of <see cref="GraphDocument.Connect"/>.</summary>
        private static GraphDocument WithRawEdge(GraphDocument document, SlotReference output, SlotReference input)
        {
            var edges = (JsonArray)document.Root.Json["m_Edges"]!;
            JsonObject End(SlotReference end) => new JsonObject()
                .Set("m_Node", new JsonObject().Set("m_Id", new JsonString(end.NodeId)))
                .Set("m_SlotId", JsonNumber.FromInteger(end.SlotId));
            edges.Add(new JsonObject().Set("m_OutputSlot", End(output)).Set("m_InputSlot", End(input)));
            return Reread(document);
        }

        [Test]
        public void TheSeedIsValid()
        {
            var problems = Validator.Validate(Load());
            Assert.That(problems.Where(p => p.Severity == DiagnosticSeverity.Error), Is.Empty, string.Join(" | ", problems));
        }

        [Test]
        public void DanglingEdge()
        {
            var document = Load();
            var add = First(document, "AddNode");
            var error = SingleError(WithRawEdge(document, new SlotReference("0123456789abcdef0123456789abcdef", 0), new SlotReference(add.Id, 1)), "which is not in the graph");
            Assert.That(error.ObjectId, Is.EqualTo("0123456789abcdef0123456789abcdef"));
        }

        [Test]
        public void EdgeFromAnInputSlot()
        {
            var document = Load();
            var add = First(document, "AddNode");
            var one = First(document, "OneMinusNode");
            var error = SingleError(WithRawEdge(document, new SlotReference(one.Id, 0), new SlotReference(add.Id, 1)), "which is an input slot");
            Assert.That(error.ObjectId, Is.EqualTo(add.Id));
        }

        [Test]
        public void TypeMismatch()
        {
            var document = Load();
            var textureProperty = document.Nodes.First(n => n.Kind == NodeKind.Property && n.Slots[0].TypeName.EndsWith("Texture2DMaterialSlot"));
            var multiply = First(document, "MultiplyNode");
            document.Connect(textureProperty.Slots[0], multiply.FindSlot(1)!);
            var error = SingleError(Reread(document), "cannot accept input of type Texture2D");
            Assert.That(error.ObjectId, Is.EqualTo(multiply.Id));
        }

        [Test]
        public void Cycle()
        {
            var document = Load();
            var edge = document.Edges.First(e => document.FindNode(e.Input.NodeId)!.Kind == NodeKind.Regular && document.FindNode(e.Output.NodeId)!.Kind == NodeKind.Regular);
            var downstream = document.FindNode(edge.Input.NodeId)!;
            var upstream = document.FindNode(edge.Output.NodeId)!;
            var output = downstream.Slots.First(s => s.Direction == SlotDirection.Output);
            var input = upstream.Slots.FirstOrDefault(s => s.Direction == SlotDirection.Input && document.EdgeInto(s.Reference) == null) ?? upstream.Slots.First(s => s.Direction == SlotDirection.Input);
            if (document.EdgeInto(input.Reference) is GraphEdge existing) document.Disconnect(existing);
            SingleError(WithRawEdge(document, output.Reference, input.Reference), "the graph has a cycle");
        }

        [Test]
        public void FragmentOnlyChainIntoAVertexBlock()
        {
            var document = Load();
            var sample = First(document, "SampleTexture2DNode");
            document.Connect(sample.FindSlot(0)!, Block(document, "VertexDescription.Position").Slot);
            var error = SingleError(Reread(document), "feeds the vertex block VertexDescription.Position");
            Assert.That(error.ObjectId, Is.EqualTo(sample.Id));
        }

        [Test]
        public void TwoEdgesIntoOneInput()
        {
            var document = Load();
            var fed = document.Edges.First(e => document.FindNode(e.Input.NodeId)!.Kind == NodeKind.Regular);
            var time = First(document, "TimeNode");
            var error = SingleError(WithRawEdge(document, new SlotReference(time.Id, 0), fed.Input), "has 2 edges; an input takes one");
            Assert.That(error.ObjectId, Is.EqualTo(fed.Input.NodeId));
        }

        [Test]
        public void MissingSlot()
        {
            var document = Load(IntersectionGlow);
            var add = First(document, "AddNode");
            var slotRefs = (JsonArray)add.Json["m_Slots"]!;
            slotRefs.RemoveAt(1);
            var error = SingleError(Reread(document), "has no slot B (1)");
            Assert.That(error.ObjectId, Is.EqualTo(add.Id));
        }

        /// <summary>One Minus with a slot 7 its code does not create (an input, as a vendor's build might add), connected or not.</summary>
        private static GraphDocument WithExtraSlot(bool connected)
        {
            var document = Load(IntersectionGlow);
            var one = First(document, "OneMinusNode");
            var extra = one.Slots[0].Json.Clone() as JsonObject;
            extra!.Set("m_ObjectId", new JsonString("fedcba9876543210fedcba9876543210")).Set("m_Id", JsonNumber.FromInteger(7));
            ((JsonArray)one.Json["m_Slots"]!).Add(new JsonObject().Set("m_Id", new JsonString("fedcba9876543210fedcba9876543210")));
            string text = document.ToText() + JsonPrinter.Print(extra, 0, "\n") + "\n\n";
            var result = GraphDocument.Parse(text, document.FilePath);
            if (!connected) return result;
            return WithRawEdge(result, new SlotReference(First(result, "UVNode").Id, 0), new SlotReference(one.Id, 7));
        }

        [Test]
        public void ExtraSlotWithAnEdgeIsAnError()
        {
            var document = WithExtraSlot(connected: true);
            var error = SingleError(document, "its code does not create; Unity deletes it and its edges");
            Assert.That(error.ObjectId, Is.EqualTo(First(document, "OneMinusNode").Id));
        }

        [Test]
        public void ExtraSlotWithoutAnEdgeIsAWarning()
        {
            var document = WithExtraSlot(connected: false);
            var problems = Validator.Validate(document);
            Assert.That(problems.Where(p => p.Severity == DiagnosticSeverity.Error), Is.Empty, "Unity's load removes the slot and nothing else changes");
            Assert.That(problems.Single(p => p.Message.Contains("its code does not create")).Severity, Is.EqualTo(DiagnosticSeverity.Warning));
        }

        [Test]
        public void WrongSlotType()
        {
            var document = Load(IntersectionGlow);
            var add = First(document, "AddNode");
            add.FindSlot(0)!.Json.Set("m_Type", new JsonString("UnityEditor.ShaderGraph.Vector1MaterialSlot"));
            var error = SingleError(Reread(document), "is a Vector1MaterialSlot, expected a DynamicVectorMaterialSlot");
            Assert.That(error.ObjectId, Is.EqualTo(add.Id));
        }

        [Test]
        public void SlotDifferencesInOlderFilesAreWarnings()
        {
            // Hologram was saved before Shader Graph 14: Unity rebuilds such slots on load.
            var document = Load();
            var add = First(document, "AddNode");
            add.FindSlot(0)!.Json.Set("m_Type", new JsonString("UnityEditor.ShaderGraph.Vector1MaterialSlot"));
            var problems = Validator.Validate(Reread(document)).Where(d => d.Message.Contains("expected a DynamicVectorMaterialSlot")).ToList();
            Assert.That(problems.Select(p => p.Severity), Is.EqualTo(new[] { DiagnosticSeverity.Warning }));
        }

        [Test]
        public void BlockNotValidForTheTarget()
        {
            var document = Load();
            var definition = new NodeSpec("UnityEditor.ShaderGraph.BlockNode", "SurfaceDescription.BentNormal") { BlockStage = ShaderStage.Fragment };
            var slot = new SlotSpec("UnityEditor.ShaderGraph.NormalMaterialSlot", 0, "Bent Normal", SlotDirection.Input, "BentNormal", StageCapability.Fragment);
            slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_Value", new JsonObject().Set("x", JsonNumber.FromFloat(0)).Set("y", JsonNumber.FromFloat(0)).Set("z", JsonNumber.FromFloat(1))));
            slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_DefaultValue", new JsonObject().Set("x", JsonNumber.FromFloat(0)).Set("y", JsonNumber.FromFloat(0)).Set("z", JsonNumber.FromFloat(1))));
            slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_Labels", new JsonArray()));
            slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_Space", JsonNumber.FromInteger(3)));
            definition.Slots.Add(slot);
            definition.Settings.Add(new KeyValuePair<string, JsonNode>("m_SerializedDescriptor", new JsonString("SurfaceDescription.BentNormal")));
            var block = document.AddNode(definition);
            document.Connect(First(document, "FresnelNode").Slots.First(s => s.Direction == SlotDirection.Output), block.FindSlot(0)!);
            var error = SingleError(Reread(document), "is not a block of the graph's targets");
            Assert.That(error.ObjectId, Is.EqualTo(block.Id));
        }

        [Test]
        public void PropertyNodeWithoutProperty()
        {
            var document = Load();
            var node = document.Nodes.First(n => n.Kind == NodeKind.Property);
            var list = (JsonArray)document.Root.Json["m_Properties"]!;
            for (int i = list.Count - 1; i >= 0; i--)
                if (((JsonString)((JsonObject)list[i])["m_Id"]!).Value == node.PropertyId) list.RemoveAt(i);
            var error = SingleError(Reread(document), "reads property");
            Assert.That(error.ObjectId, Is.EqualTo(node.Id));
        }

        [Test]
        public void DuplicateObjectId()
        {
            var document = Load();
            var add = First(document, "AddNode");
            string text = document.ToText() + JsonPrinter.Print(add.Json, 0, "\n") + "\n\n";
            var error = SingleError(GraphDocument.Parse(text, document.FilePath), "is used by more than one object");
            Assert.That(error.ObjectId, Is.EqualTo(add.Id));
        }
    }
}
