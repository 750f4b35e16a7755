#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Genome
{
    /// <summary>
    /// The fingerprint that tells a new graph from a copy: blind to ids, positions, names and groups,
    /// sensitive to every value, setting and edge the shader reads. Checked by editing real files' text.
    /// </summary>
    [TestFixture]
    public sealed class GraphFingerprintTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";

        private static GraphDocument Load() => GraphDocument.Load(Corpus.PathOf(Hologram));

        /// <summary>The file's text with every object id replaced by another (consistently), every node moved and renamed.</summary>
        private static string Disguised(string text)
        {
            var ids = new Dictionary<string, string>(StringComparer.Ordinal);
            var random = new Random(5);
            text = Regex.Replace(text, "\"[0-9a-f]{32}\"", m =>
            {
                if (!ids.TryGetValue(m.Value, out var other)) ids[m.Value] = other = "\"" + string.Concat(Enumerable.Range(0, 32).Select(_ => "0123456789abcdef"[random.Next(16)])) + "\"";
                return other;
            });
            text = Regex.Replace(text, "(\"m_Position\": \\{\\s*\"serializedVersion\": \"2\",\\s*\"x\": )(-?[0-9.e+-]+)", m => m.Groups[1].Value + "1234.5");
            return Regex.Replace(text, "(\"m_Name\": \")([^\"]*)\"", m => m.Groups[1].Value + "Renamed " + m.Groups[2].Value + "\"");
        }

        [Test]
        public void IdsPositionsAndNamesDoNotCount()
        {
            var document = Load();
            string disguised = Disguised(document.ToText());
            Assert.That(disguised, Is.Not.EqualTo(document.ToText()));
            Assert.That(GraphFingerprint.Of(GraphDocument.Parse(disguised, "Other.shadergraph")), Is.EqualTo(GraphFingerprint.Of(document)));
        }

        [Test]
        public void EveryValueSettingAndEdgeTheShaderReadsCounts()
        {
            string original = GraphFingerprint.Of(Load());
            var genome = new GenomeView(Load());
            var used = new HashSet<string>(genome.Blocks.SelectMany(genome.Subtree).Select(n => n.Id));
            int checkedValues = 0;
            foreach (var id in used)
            {
                // An unconnected input's value of a node that feeds a block.
                var document = Load();
                var node = document.FindNode(id)!;
                var fed = new HashSet<int>(document.Edges.Where(e => e.Input.NodeId == id).Select(e => e.Input.SlotId));
                var slot = node.Slots.FirstOrDefault(s => s.Direction == SlotDirection.Input && !fed.Contains(s.SlotId)
                    && (s.Value is JsonNumber || (s.Value as JsonObject)?["x"] is JsonNumber));
                if (slot == null) continue;
                if (slot.Value is JsonNumber number) slot.SetValue(JsonNumber.FromFloat(number.ToSingle() + 0.25f));
                else
                {
                    var vector = (JsonObject)slot.Value!.Clone();
                    vector.Set("x", JsonNumber.FromFloat(((JsonNumber)vector["x"]!).ToSingle() + 0.25f));
                    slot.SetValue(vector);
                }
                Assert.That(GraphFingerprint.Of(GraphDocument.Parse(document.ToText(), document.FilePath)), Is.Not.EqualTo(original), $"{node}.{slot.DisplayName}");
                checkedValues++;
            }
            Assert.That(checkedValues, Is.GreaterThan(3));

            var rewired = Load();
            var edge = rewired.Edges.First(e => used.Contains(e.Output.NodeId));
            rewired.Disconnect(edge);
            Assert.That(GraphFingerprint.Of(rewired), Is.Not.EqualTo(original), "an edge removed");

            var property = Load();
            var input = property.Properties.First(p => p.Value is JsonNumber);
            input.SetValue(JsonNumber.FromFloat(((JsonNumber)input.Value!).ToSingle() + 1));
            Assert.That(GraphFingerprint.Of(property), Is.Not.EqualTo(original), "a property default changed");

            // A property's reference name is how the shader (and, for a global, the engine) finds it.
            var renamed = Load();
            var named = renamed.Properties.First(p => p.Json["m_DefaultReferenceName"] is JsonString);
            named.Json.Set("m_OverrideReferenceName", new JsonString("_SomewhereElse"));
            Assert.That(GraphFingerprint.Of(renamed), Is.Not.EqualTo(original), "a reference name changed");

            var setting = Load();
            var withSetting = setting.Nodes.First(n => used.Contains(n.Id) && n.ShortTypeName == "SampleTexture2DNode");
            withSetting.SetSetting("m_TextureType", JsonNumber.FromInteger(1));
            Assert.That(GraphFingerprint.Of(setting), Is.Not.EqualTo(original), "a setting changed");
        }

        /// <summary>
        /// Objects as read are hashed once per text (copies share it): an edit made after a document
        /// was hashed, to a node's slot or to a property its unchanged node reads, still counts.
        /// </summary>
        [Test]
        public void EditsAfterHashingCount()
        {
            var document = Load();
            string original = GraphFingerprint.Of(document);
            Assert.That(GraphFingerprint.Of(document.Copy()), Is.EqualTo(original), "a copy");

            var genome = new GenomeView(document);
            var used = new HashSet<string>(genome.Blocks.SelectMany(genome.Subtree).Select(n => n.Id));
            var fed = new HashSet<SlotReference>(document.Edges.Select(e => e.Input));
            var slot = document.Nodes.Where(n => used.Contains(n.Id)).SelectMany(n => n.Slots)
                .First(s => s.Direction == SlotDirection.Input && !fed.Contains(s.Reference) && s.Value is JsonNumber);
            slot.SetValue(JsonNumber.FromFloat(((JsonNumber)slot.Value!).ToSingle() + 0.25f));
            string edited = GraphFingerprint.Of(document);
            Assert.That(edited, Is.Not.EqualTo(original), $"{slot.Node}.{slot.DisplayName} edited in place");

            var input = document.Properties.First(p => p.Value is JsonNumber);
            input.SetValue(JsonNumber.FromFloat(((JsonNumber)input.Value!).ToSingle() + 1));
            Assert.That(GraphFingerprint.Of(document), Is.Not.EqualTo(edited), "a property default changed in place");
            Assert.That(GraphFingerprint.Of(Load()), Is.EqualTo(original), "the file read again");
        }

        [Test]
        public void WhatTheShaderDoesNotReadDoesNotCount()
        {
            var document = Load();
            string original = GraphFingerprint.Of(document);
            // The value of a connected input, and a node that feeds no block.
            var connected = document.Edges.Select(e => document.FindSlot(e.Input)!).First(s => s.Value is JsonNumber && s.Node.Kind != NodeKind.Block);
            connected.SetValue(JsonNumber.FromFloat(42));
            var loose = NodeFactory.Create(document, NodeCatalog.Default.Find("UnityEditor.ShaderGraph.SineNode")!, -5000, -5000);
            document.Connect(document.Nodes.First(n => n.ShortTypeName == "TimeNode").FindSlot(0)!, loose.FindSlot(0)!);
            Assert.That(GraphFingerprint.Of(GraphDocument.Parse(document.ToText(), document.FilePath)), Is.EqualTo(original));
        }
    }
}
