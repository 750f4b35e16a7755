#nullable enable
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>
    /// The model read from each corpus file agrees with facts recorded independently in the
    /// corpus manifest (format, node count, targets, lit or unlit) and with plain text counts.
    /// </summary>
    [TestFixture]
    public sealed class CorpusModelTests
    {
        private static IReadOnlyDictionary<string, IReadOnlyDictionary<string, string>>? manifest;

        private static IReadOnlyDictionary<string, string> Row(string relative)
        {
            manifest ??= Corpus.Manifest();
            Assert.That(manifest.ContainsKey(relative), Is.True, $"{relative} is not in MANIFEST.tsv");
            return manifest[relative];
        }

        [TestCaseSource(typeof(Corpus), nameof(Corpus.FileCases))]
        public void AgreesWithManifest(string relative)
        {
            var row = Row(relative);
            var document = GraphDocument.Load(Corpus.PathOf(relative));

            Assert.That(document.Format, Is.EqualTo(row["format"] == "legacy" ? DocumentFormat.Legacy : DocumentFormat.MultiJson));
            Assert.That(document.Nodes.Count, Is.EqualTo(int.Parse(row["node_count"])), "node count (m_Nodes or m_SerializableNodes entries)");
            Assert.That(document.IsSubGraph, Is.EqualTo(row["lit_unlit"] == "subgraph"), "sub-graph");

            string litUnlit = row["lit_unlit"];
            if (document.Format == DocumentFormat.MultiJson && !document.IsSubGraph)
            {
                // The manifest counts every sub-target object in the file, active or kept aside (HDRP keeps inactive ones).
                var subTargets = document.Targets.Where(t => t.SubTarget != null).Select(t => t.SubTarget!)
                    .Concat(document.UnownedObjects.Where(o => o.TypeName.EndsWith("SubTarget")));
                var shading = new SortedSet<string>(subTargets.Select(o => GraphTarget.ShadingOf(o.ShortTypeName))
                    .Where(s => s != ShadingModel.Other).Select(s => s == ShadingModel.Lit ? "lit" : "unlit"));
                Assert.That(shading.Count == 0 ? "-" : string.Join("+", shading), Is.EqualTo(litUnlit), "lit/unlit of the sub-targets");
                Assert.That(document.Targets.Where(t => t.Pipeline != RenderPipeline.VisualEffect).All(t => t.SubTarget != null), Is.True, "every SRP target has its active sub-target");
                Assert.That(PipelineSet(document), Is.EqualTo(ExpectedPipelines(row["target"])), "target pipelines");
            }
            else if (document.Format == DocumentFormat.Legacy && !document.IsSubGraph)
            {
                string shading = document.Shading == ShadingModel.Lit ? "lit" : document.Shading == ShadingModel.Unlit ? "unlit" : "-";
                Assert.That(shading, Is.EqualTo(litUnlit), "lit/unlit of the master node");
                Assert.That(document.MasterNode, Is.Not.Null, "legacy shader graphs have a master node");
            }
        }

        [TestCaseSource(typeof(Corpus), nameof(Corpus.FileCases))]
        public void EdgesSlotsAndInputsMatchTheText(string relative)
        {
            string path = Corpus.PathOf(relative);
            string text = File.ReadAllText(path);
            var document = GraphDocument.Load(path);
            // Each edge has exactly one output end, in either format (escaped once in legacy files).
            int edgeEnds = Regex.Matches(text, document.Format == DocumentFormat.Legacy ? "\\\\\"m_OutputSlot\\\\\"" : "\"m_OutputSlot\"").Count;
            Assert.That(document.Edges.Count, Is.EqualTo(edgeEnds), "edges");
            foreach (var edge in document.Edges)
                Assert.That(document.FindNode(edge.Output.NodeId) != null || document.Diagnostics.Any(d => d.Message.Contains(edge.Output.NodeId)), Is.True,
                    $"edge {edge} starts at a node that exists, or a diagnostic says it does not");
            foreach (var node in document.Nodes)
                foreach (var slot in node.Slots)
                    Assert.That(slot.Node, Is.SameAs(node));
            if (document.Format == DocumentFormat.MultiJson)
            {
                int slotObjects = Regex.Matches(text, "\"m_Type\": \"[A-Za-z0-9.]+MaterialSlot\"").Count;
                Assert.That(document.Nodes.Sum(n => n.Slots.Count) + document.UnownedObjects.Count(o => o.TypeName.EndsWith("MaterialSlot")), Is.EqualTo(slotObjects), "slot objects");
                int properties = Regex.Matches(text, "\"m_Type\": \"[A-Za-z0-9.]+ShaderProperty\"").Count;
                Assert.That(document.Properties.Count + document.UnownedObjects.Count(o => o.TypeName.EndsWith("ShaderProperty")), Is.EqualTo(properties), "properties");
            }
        }

        private static SortedSet<RenderPipeline> PipelineSet(GraphDocument document) =>
            new SortedSet<RenderPipeline>(document.Targets.Select(t => t.Pipeline).Where(p => p != RenderPipeline.Unknown));

        private static SortedSet<RenderPipeline> ExpectedPipelines(string target)
        {
            var set = new SortedSet<RenderPipeline>();
            foreach (var part in target.Split(' ')[0].Split('+'))
            {
                if (part == "URP") set.Add(RenderPipeline.Universal);
                else if (part == "HDRP") set.Add(RenderPipeline.HighDefinition);
                else if (part == "BuiltIn") set.Add(RenderPipeline.BuiltIn);
                else if (part == "VFX") set.Add(RenderPipeline.VisualEffect);
            }
            return set;
        }
    }
}
