#nullable enable
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Validation
{
    /// <summary>Cases found in review of the document, validator and upgrader code, one test each.</summary>
    [TestFixture]
    public sealed class ReviewRegressionTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";

        private static GraphDocument Load() => GraphDocument.Load(Corpus.PathOf(Hologram));

        private static GraphNode Make(GraphDocument document, string type) =>
            NodeFactory.Create(document, NodeCatalog.Default.Find("UnityEditor.ShaderGraph." + type)!, -1000, 0);

        [Test]
        public void MatrixProductsReachedTwiceResolveToMatrices()
        {
            // Matrix4 -> Multiply B (both inputs) -> Multiply C (both inputs from B) -> Determinant: a diamond, not a cycle.
            var document = Load();
            var matrix = Make(document, "Matrix4Node");
            var b = Make(document, "MultiplyNode");
            var c = Make(document, "MultiplyNode");
            var determinant = Make(document, "MatrixDeterminantNode");
            document.Connect(matrix.FindSlot(0)!, b.FindSlot(0)!);
            document.Connect(matrix.FindSlot(0)!, b.FindSlot(1)!);
            document.Connect(b.FindSlot(2)!, c.FindSlot(0)!);
            document.Connect(b.FindSlot(2)!, c.FindSlot(1)!);
            document.Connect(c.FindSlot(2)!, determinant.FindSlot(0)!);
            var errors = new GraphValidator(NodeCatalog.Default).Validate(document).Where(d => d.Severity == DiagnosticSeverity.Error);
            Assert.That(errors, Is.Empty);
        }

        [Test]
        public void ABadMemberFoundWhileValidatingMakesTheFileUnreadableNotACrash()
        {
            string text = Load().ToText().Replace("\"m_SlotType\": 1,", "\"m_SlotType\": 7,");
            string path = Path.Combine(Path.GetTempPath(), "shaderevo-" + Guid.NewGuid().ToString("N") + ".shadergraph");
            File.WriteAllText(path, text);
            try
            {
                var check = FileCheck.Run(path, new GraphValidator(NodeCatalog.Default));
                Assert.That(check.Readable, Is.False);
                Assert.That(check.ReadError, Does.Contain("to be 0 (input) or 1 (output), found 7"));
            }
            finally
            {
                File.Delete(path);
            }
        }

        [Test]
        public void NumbersOutOfRangeAreLocatedErrors()
        {
            var document = Load();
            var node = document.Nodes.First(n => n.Kind == NodeKind.Regular);
            string text = document.ToText();
            string marker = "\"m_ObjectId\": \"" + node.Id + "\"";
            int at = text.IndexOf("\"x\": ", text.IndexOf(marker, StringComparison.Ordinal), StringComparison.Ordinal) + 5;
            int end = text.IndexOf(',', at);
            var broken = GraphDocument.Parse(text.Substring(0, at) + "1e39" + text.Substring(end), "Big.shadergraph");
            var e = Assert.Throws<ShaderGraphFormatException>(() => { _ = broken.FindNode(node.Id)!.Position; })!;
            Assert.That(e.Message, Does.StartWith("Big.shadergraph:").And.Contain("within the range of a float, found 1e39"));
        }

        [Test]
        public void LoneSurrogatesAreEscapedSoTheFileCanBeSaved()
        {
            var document = Load();
            var node = document.Nodes.First(n => n.Kind == NodeKind.Regular);
            node.SetSetting("m_Comment", new JsonString("broken \ud800 pair"));
            var bytes = document.ToBytes();
            Assert.That(System.Text.Encoding.UTF8.GetString(bytes), Does.Contain("broken \\ud800 pair"));
            Assert.That(((JsonString)GraphDocument.FromBytes(bytes, "x.shadergraph").FindNode(node.Id)!.GetSetting("m_Comment")!).Value, Is.EqualTo("broken \ud800 pair"));
        }

        [Test]
        public void AddingABlockWithoutItsContextChangesNothing()
        {
            var document = GraphDocument.Load(Corpus.PathOf("github-RadonRaph-ShaderGraphLighting/EnvironmentReflection.shadersubgraph"));
            string before = document.ToText();
            var spec = new NodeSpec("UnityEditor.ShaderGraph.BlockNode", "SurfaceDescription.BaseColor") { BlockStage = ShaderStage.Fragment };
            var graph = (JsonObject)document.Root.Json;
            graph.Remove("m_FragmentContext");
            var reread = GraphDocument.Parse(document.ToText(), document.FilePath);
            string text = reread.ToText();
            Assert.That(() => reread.AddNode(spec), Throws.InvalidOperationException);
            Assert.That(reread.ToText(), Is.EqualTo(text));
            Assert.That(before, Is.Not.EqualTo(text));
        }

        [Test]
        public void ASpecAndCatalogValuesCanBeUsedMoreThanOnce()
        {
            var document = Load();
            var definition = NodeCatalog.Default.Find("UnityEditor.ShaderGraph.BlendNode")!;
            var spec = NodeFactory.Spec(definition, 0, 0);
            var first = document.AddNode(spec);
            var second = document.AddNode(spec);
            var mode = definition.FindSetting("m_BlendMode")!;
            first.SetSetting("m_BlendMode", mode.Values[0]);
            second.SetSetting("m_BlendMode", mode.Values[0]);
            Assert.That(GraphDocument.Parse(document.ToText(), document.FilePath).Diagnostics, Is.Empty);
        }

        [Test]
        public void DottedSettingsCanBeRead()
        {
            var document = Load();
            var node = Make(document, "ColorspaceConversionNode");
            node.SetSetting("m_Conversion.to", JsonNumber.FromInteger(1));
            Assert.That(node.GetSetting("m_Conversion.to")!.ToString(), Is.EqualTo("1"));
        }

        [Test]
        public void RemovingTheOutputNodeClearsIt()
        {
            var document = GraphDocument.Load(Corpus.PathOf("github-RadonRaph-ShaderGraphLighting/EnvironmentReflection.shadersubgraph"));
            document.RemoveNode(document.OutputNode!);
            Assert.That(document.OutputNode, Is.Null);
            Assert.That(GraphDocument.Parse(document.ToText(), document.FilePath).Diagnostics, Is.Empty);
        }

        [Test]
        public void BlankLinesBeforeTheFirstObjectAreSkippedAsUnityDoes()
        {
            string text = "\n\n" + Load().ToText();
            var document = GraphDocument.Parse(text, "Blank.shadergraph");
            Assert.That(document.Nodes.Count, Is.GreaterThan(0));
            Assert.That(document.ToText(), Is.EqualTo(text));
        }
    }
}
