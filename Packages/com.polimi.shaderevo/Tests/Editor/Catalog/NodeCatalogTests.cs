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

namespace Polimi.ShaderEvo.Core.Tests.Catalog
{
    /// <summary>The catalog agrees with every real node of its types, and the factory makes nodes shaped as Unity writes them.</summary>
    [TestFixture]
    public sealed class NodeCatalogTests
    {
        private static readonly NodeCatalog Catalog = NodeCatalog.Default;

        /// <summary>Multi-JSON corpus documents, read once.</summary>
        private static readonly Lazy<List<(string File, GraphDocument Document)>> Documents = new Lazy<List<(string, GraphDocument)>>(() =>
            Corpus.RelativeFiles().Select(f => (f, GraphDocument.Load(Corpus.PathOf(f)))).Where(d => d.Item2.Format == DocumentFormat.MultiJson).ToList());

        /// <summary>Files saved by Unity 2022.3 (Shader Graph 14), the shape the catalog's nodes have (Unity 6 adds members).</summary>
        private static readonly Lazy<HashSet<string>> Unity2022 = new Lazy<HashSet<string>>(() =>
            new HashSet<string>(Corpus.Manifest().Where(r => r.Value["project_unity_version"].StartsWith("2022.3") && !r.Value["source"].Contains("Tuanjie")).Select(r => r.Key)));

        private static bool IsShaderGraph14(GraphNode node) => node.Json["m_DismissedVersion"] != null;

        [Test]
        public void CoversTheStockNodesOfTheFormatNotes()
        {
            Assert.That(Catalog.Nodes.Count, Is.GreaterThanOrEqualTo(90));
            string[] required =
            {
                "AddNode", "SubtractNode", "MultiplyNode", "DivideNode", "PowerNode", "LerpNode", "SmoothstepNode", "StepNode", "ClampNode",
                "SaturateNode", "OneMinusNode", "RemapNode", "SineNode", "CosineNode", "MinimumNode", "MaximumNode", "FractionNode",
                "Vector1Node", "Vector2Node", "Vector3Node", "Vector4Node", "ColorNode", "TimeNode", "UVNode", "PositionNode",
                "NormalVectorNode", "ViewDirectionNode", "FresnelNode", "SplitNode", "CombineNode", "SwizzleNode", "BranchNode",
                "ComparisonNode", "TilingAndOffsetNode", "RotateNode", "TwirlNode", "PolarCoordinatesNode", "NoiseNode",
                "GradientNoiseNode", "VoronoiNode", "CheckerboardNode", "EllipseNode", "RectangleNode", "PolygonNode", "BlendNode",
                "ContrastNode", "HueNode", "SaturationNode", "NormalBlendNode", "NormalStrengthNode", "SampleTexture2DNode",
                "SampleTexture2DLODNode", "SampleGradient", "DDXNode", "DDYNode",
            };
            var missing = required.Where(r => Catalog.Find("UnityEditor.ShaderGraph." + r) == null).ToList();
            Assert.That(missing, Is.Empty);
        }

        [Test]
        public void EveryCorpusNodeOfACatalogTypeHasTheCatalogsSlots()
        {
            int checkedNodes = 0;
            var problems = new List<string>();
            foreach (var (file, document) in Documents.Value)
            {
                foreach (var node in document.Nodes)
                {
                    var definition = Catalog.Find(node.TypeName);
                    if (definition == null) continue;
                    checkedNodes++;
                    var slots = definition.SlotsFor(node.Json);
                    foreach (var slot in node.Slots)
                    {
                        var expected = slots.FirstOrDefault(s => s.Id == slot.SlotId);
                        if (expected == null)
                        {
                            if (IsShaderGraph14(node)) problems.Add($"{file}: {node} has slot {slot.SlotId} the catalog lacks");
                            continue;
                        }
                        if (expected.Direction != slot.Direction) problems.Add($"{file}: {node} slot {slot.SlotId} direction");
                        if (!expected.Allows(slot.TypeName)) problems.Add($"{file}: {node} slot {slot.SlotId} is {slot.TypeName}, catalog {expected.TypeName}");
                    }
                    if (IsShaderGraph14(node))
                        foreach (var expected in slots)
                            if (node.FindSlot(expected.Id) == null) problems.Add($"{file}: {node} lacks slot {expected.Id}");
                }
            }
            Assert.That(checkedNodes, Is.GreaterThan(3000));
            Assert.That(problems, Is.Empty, string.Join("\n", problems.Take(40)));
        }

        [Test]
        public void FactoryNodesHaveTheKeysOfUnitysNodes()
        {
            // A Shader Graph 14 host: new nodes take the shapes of the file they join (DocumentShapeTests).
            var host = GraphDocument.Load(Corpus.PathOf("github-daniel-ilett-shader-graph-basics-2022-3/IntersectionGlow.shadergraph"));
            int compared = 0;
            var problems = new List<string>();
            foreach (var definition in Catalog.Nodes)
            {
                var unity = Documents.Value.Where(d => Unity2022.Value.Contains(d.File)).SelectMany(d => d.Document.Nodes)
                    .FirstOrDefault(n => n.TypeName == definition.TypeName && IsShaderGraph14(n) && n.SgVersion == definition.Version);
                if (unity == null) continue;
                var made = NodeFactory.Create(host, definition, 0, 0);
                compared++;
                var madeKeys = string.Join(",", made.Json.Members.Select(m => m.Key));
                var unityKeys = string.Join(",", unity.Json.Members.Select(m => m.Key));
                if (madeKeys != unityKeys) problems.Add($"{definition}: made {madeKeys}\n   Unity {unityKeys}");
                foreach (var slot in made.Slots)
                {
                    var real = unity.FindSlot(slot.SlotId);
                    if (real == null) continue;
                    var a = string.Join(",", slot.Json.Members.Select(m => m.Key));
                    var b = string.Join(",", real.Json.Members.Select(m => m.Key));
                    if (a != b) problems.Add($"{definition} slot {slot.SlotId}: made {a}\n   Unity {b}");
                }
            }
            Assert.That(compared, Is.GreaterThan(40), "most catalog types have a Shader Graph 14 instance in the corpus");
            Assert.That(problems, Is.Empty, string.Join("\n", problems.Take(30)));
        }

        [Test]
        public void FactoryNodesValidateAndRoundTrip()
        {
            var document = GraphDocument.Load(Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph"));
            document.Ids = new SeededIdSource(3);
            float y = 0;
            foreach (var definition in Catalog.Nodes) NodeFactory.Create(document, definition, -2000, y += 150);
            var reread = GraphDocument.Parse(document.ToText(), document.FilePath);
            var errors = new GraphValidator(Catalog).Validate(reread).Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
            Assert.That(errors, Is.Empty, string.Join("\n", errors));
            Assert.That(reread.Nodes.Count, Is.EqualTo(document.Nodes.Count));
            foreach (var definition in Catalog.Nodes)
            {
                var node = reread.Nodes.Last(n => n.TypeName == definition.TypeName);
                Assert.That(node.SgVersion, Is.EqualTo(definition.Version), definition.ToString());
                Assert.That(node.Slots.Select(s => s.SlotId), Is.EqualTo(definition.Slots.Select(s => s.Id)), definition.ToString());
            }
        }

        [Test]
        public void SettingsListTheirDefaultAmongTheirValues()
        {
            foreach (var definition in Catalog.Nodes)
                foreach (var setting in definition.Settings)
                {
                    Assert.That(setting.Values.Select(v => v.ToString()), Does.Contain(setting.Default.ToString()), $"{definition} {setting.Name}");
                    Assert.That(NodeDefinition.At(definition.Fields, setting.Name), Is.Not.Null, $"{definition} {setting.Name} is one of its fields");
                    Assert.That(setting.Labels.Count == 0 || setting.Labels.Count == setting.Values.Count, Is.True, $"{definition} {setting.Name} labels");
                }
        }

        [Test]
        public void BadCatalogDataIsReportedWithItsPlace()
        {
            var e = Assert.Throws<ShaderGraphFormatException>(() => NodeCatalog.Parse("{\n    \"nodes\": [\n        {\"type\": \"X\", \"title\": \"X\", \"slots\": [{\"type\": \"T\", \"id\": 0, \"name\": \"A\", \"direction\": \"up\"}]}\n    ]\n}", "nodes.json"))!;
            Assert.That(e.Message, Does.StartWith("nodes.json:3:").And.Contain("\"input\" or \"output\""));
        }

        [Test]
        public void SampleVirtualTextureMatchesShaderGraph14()
        {
            // Read in Shader Graph 14's SampleVirtualTextureNode: its constructor's synonyms, and UpdateLayerOutputSlots,
            // which makes the layer outputs usable in every stage when there is no feedback and the LOD is explicit.
            var node = NodeCatalog.Default.Find("UnityEditor.ShaderGraph.SampleVirtualTextureNode")!;
            Assert.That(node.Synonyms, Is.EqualTo(new[] { "buffer" }));
            JsonObject Settings(int lod, bool noFeedback) => new JsonObject()
                .Set("m_LodCalculation", JsonNumber.FromInteger(lod)).Set("m_NoFeedback", JsonLiteral.FromBoolean(noFeedback));
            var outputs = new[] { 11, 12, 13, 14 };
            foreach (var (lod, noFeedback, stage) in new[] { (1, true, StageCapability.All), (1, false, StageCapability.Fragment), (0, true, StageCapability.Fragment), (2, true, StageCapability.Fragment) })
            {
                var slots = node.SlotsFor(Settings(lod, noFeedback));
                Assert.That(outputs.Select(id => slots.First(s => s.Id == id).Stage), Is.All.EqualTo(stage), $"LOD calculation {lod}, no feedback {noFeedback}");
                Assert.That(slots.Any(s => s.Id == 2), Is.EqualTo(lod == 1), "the LOD input exists in LOD mode only");
            }
        }
    }
}
