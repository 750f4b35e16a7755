#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>
    /// Edits keep the document consistent, re-read to the edited model, and change only the bytes
    /// of the objects they touch.
    /// </summary>
    [TestFixture]
    public sealed class EditingTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";
        private const string LegacyFile = "github-gamedevbill-Tutorials/CartFire.shadergraph";

        private static GraphDocument Load(string relative) => GraphDocument.Load(Corpus.PathOf(relative));

        private static GraphDocument Reread(GraphDocument document) => GraphDocument.Parse(document.ToText(), document.FilePath);

        /// <summary>The objects of a multi-JSON text, keyed by id (the root under "").</summary>
        private static Dictionary<string, string> Chunks(string text)
        {
            var result = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (var chunk in text.Split(new[] { "\n\n" }, StringSplitOptions.RemoveEmptyEntries))
            {
                int at = chunk.IndexOf("\"m_ObjectId\": \"", StringComparison.Ordinal);
                string id = at < 0 ? "" : chunk.Substring(at + 15, 32);
                result[chunk.Contains("UnityEditor.ShaderGraph.GraphData") ? "" : id] = chunk;
            }
            return result;
        }

        /// <summary>Ids of the objects whose text differs between two multi-JSON texts (added and removed ones included).</summary>
        private static SortedSet<string> ChangedObjects(string before, string after)
        {
            var a = Chunks(before);
            var b = Chunks(after);
            var changed = new SortedSet<string>(StringComparer.Ordinal);
            foreach (var id in a.Keys.Union(b.Keys))
                if (!a.TryGetValue(id, out var x) || !b.TryGetValue(id, out var y) || x != y) changed.Add(id);
            return changed;
        }

        private static NodeSpec AddSpec(float x, float y)
        {
            var spec = new NodeSpec("UnityEditor.ShaderGraph.AddNode", "Add") { X = x, Y = y };
            spec.Synonyms.AddRange(new[] { "addition", "sum", "plus" });
            foreach (var (id, name, direction) in new[] { (0, "A", SlotDirection.Input), (1, "B", SlotDirection.Input), (2, "Out", SlotDirection.Output) })
            {
                var slot = new SlotSpec("UnityEditor.ShaderGraph.DynamicVectorMaterialSlot", id, name, direction, name, StageCapability.All);
                slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_Value", Vector4(0, 0, 0, 0)));
                slot.Fields.Add(new KeyValuePair<string, JsonNode>("m_DefaultValue", Vector4(0, 0, 0, 0)));
                spec.Slots.Add(slot);
            }
            return spec;
        }

        private static JsonObject Vector4(float x, float y, float z, float w) => new JsonObject()
            .Set("x", JsonNumber.FromFloat(x)).Set("y", JsonNumber.FromFloat(y)).Set("z", JsonNumber.FromFloat(z)).Set("w", JsonNumber.FromFloat(w));

        [Test]
        public void MovingANodeChangesOnlyThatNode()
        {
            var document = Load(Hologram);
            string before = document.ToText();
            var node = document.Nodes.First(n => n.Kind == NodeKind.Regular);
            node.MoveTo(-1234.5f, 0.1f);
            string after = document.ToText();
            Assert.That(ChangedObjects(before, after), Is.EquivalentTo(new[] { node.Id }));
            Assert.That(after, Does.Contain("\"x\": -1234.5,").And.Contain("\"y\": 0.10000000149011612,"));
            Assert.That(Reread(document).FindNode(node.Id)!.Position, Is.EqualTo((-1234.5f, 0.1f)));
        }

        [Test]
        public void SettingASlotValueChangesOnlyThatSlot()
        {
            var document = Load(Hologram);
            string before = document.ToText();
            var slot = document.Nodes.SelectMany(n => n.Slots).First(s => s.TypeName.EndsWith("Vector1MaterialSlot") && s.Direction == SlotDirection.Input);
            slot.SetValue(JsonNumber.FromFloat(0.3f));
            Assert.That(ChangedObjects(before, document.ToText()), Is.EquivalentTo(new[] { slot.Id }));
            var reread = Reread(document);
            Assert.That(((JsonNumber)reread.FindSlot(slot.Reference)!.Value!).Lexeme, Is.EqualTo("0.30000001192092898"));
        }

        [Test]
        public void SettingANodeSettingChangesOnlyThatNode()
        {
            var document = Load(Hologram);
            string before = document.ToText();
            var node = document.Nodes.First(n => n.ShortTypeName == "ComparisonNode");
            ((JsonNumber)node.GetSetting("m_ComparisonType")!).TryToInt64(out long current);
            long next = (current + 1) % 6;
            node.SetSetting("m_ComparisonType", JsonNumber.FromInteger(next));
            Assert.That(ChangedObjects(before, document.ToText()), Is.EquivalentTo(new[] { node.Id }));
            Assert.That(((JsonNumber)Reread(document).FindNode(node.Id)!.GetSetting("m_ComparisonType")!).Lexeme, Is.EqualTo(next.ToString()));
            Assert.That(() => node.SetSetting("m_Name", new JsonString("x")), Throws.ArgumentException);
        }

        [Test]
        public void AddingAndConnectingANode()
        {
            var document = Load(Hologram);
            document.Ids = new SeededIdSource(42);
            string before = document.ToText();
            var baseColor = document.OutputBlocks.First(b => b.Name == "SurfaceDescription.BaseColor");
            var oldFeed = document.EdgeInto(baseColor.Slot.Reference)!;
            var add = document.AddNode(AddSpec(-600, 0));
            document.Connect(document.FindSlot(oldFeed.Output)!, add.FindSlot(0)!);
            document.Connect(add.FindSlot(2)!, baseColor.Slot);

            Assert.That(document.EdgeInto(baseColor.Slot.Reference)!.Output, Is.EqualTo(add.FindSlot(2)!.Reference), "the new edge replaced the old one into Base Color");
            string after = document.ToText();
            var changed = ChangedObjects(before, after);
            Assert.That(changed, Is.EquivalentTo(new[] { "", add.Id }.Concat(add.Slots.Select(s => s.Id))), "only the root and the new objects differ");

            var reread = Reread(document);
            Assert.That(reread.Diagnostics, Is.Empty);
            var node = reread.FindNode(add.Id)!;
            Assert.That(node.Slots.Select(s => (s.SlotId, s.Direction)), Is.EqualTo(new[] { (0, SlotDirection.Input), (1, SlotDirection.Input), (2, SlotDirection.Output) }));
            Assert.That(node.SgVersion, Is.EqualTo(0));
            Assert.That(reread.EdgeInto(new SlotReference(add.Id, 0))!.Output, Is.EqualTo(oldFeed.Output));
            Assert.That(reread.Edges.Count, Is.EqualTo(document.Edges.Count));

            var ids = Chunks(after).Keys.Where(k => k.Length > 0).ToList();
            Assert.That(ids, Is.Ordered.Using((IComparer<string>)StringComparer.Ordinal), "objects after the root are in id order, as Unity writes them");
            var edgeOrder = reread.Edges.Select(e => (e.Output.NodeId, e.Output.SlotId, e.Input.NodeId, e.Input.SlotId)).ToList();
            Assert.That(edgeOrder, Is.EqualTo(edgeOrder.OrderBy(e => e.Item1, StringComparer.Ordinal).ThenBy(e => e.Item2).ThenBy(e => e.Item3, StringComparer.Ordinal).ThenBy(e => e.Item4).ToList()), "edges sorted as Unity sorts them");
        }

        [Test]
        public void NewNodeHasUnitysFieldOrder()
        {
            var document = Load(Hologram);
            var add = document.AddNode(AddSpec(0, 0));
            var keys = add.Json.Members.Select(m => m.Key).ToList();
            // The same key sequence as the Add nodes Unity 2022.3 wrote in the corpus.
            var unity = GraphDocument.Load(Corpus.PathOf("github-daniel-ilett-shader-graph-basics-2022-3/IntersectionGlow.shadergraph")).Nodes
                .FirstOrDefault(n => n.ShortTypeName == "AddNode" || n.ShortTypeName == "MultiplyNode");
            Assert.That(unity, Is.Not.Null);
            var common = unity!.Json.Members.Select(m => m.Key).Where(k => GraphNode.CommonMultiJsonFields.Contains(k)).ToList();
            Assert.That(keys, Is.EqualTo(common));
        }

        [Test]
        public void ConnectRefusesCyclesAndWrongDirections()
        {
            var document = Load(Hologram);
            var a = document.AddNode(AddSpec(0, 0));
            var b = document.AddNode(AddSpec(0, 200));
            document.Connect(a.FindSlot(2)!, b.FindSlot(0)!);
            Assert.That(() => document.Connect(b.FindSlot(2)!, a.FindSlot(0)!), Throws.InvalidOperationException.With.Message.Contains("cycle"));
            Assert.That(() => document.Connect(a.FindSlot(2)!, a.FindSlot(1)!), Throws.InvalidOperationException.With.Message.Contains("cycle"));
            Assert.That(() => document.Connect(a.FindSlot(0)!, b.FindSlot(1)!), Throws.InvalidOperationException.With.Message.Contains("an input slot"));
            Assert.That(() => document.Connect(a.FindSlot(2)!, b.FindSlot(2)!), Throws.InvalidOperationException.With.Message.Contains("an output slot"));
        }

        [Test]
        public void RemovingANodeRemovesItsSlotsAndEdges()
        {
            var document = Load(Hologram);
            var node = document.Nodes.First(n => n.Kind == NodeKind.Regular && document.Edges.Any(e => e.Input.NodeId == n.Id) && document.Edges.Any(e => e.Output.NodeId == n.Id));
            int edgesBefore = document.Edges.Count;
            int touching = document.Edges.Count(e => e.Input.NodeId == node.Id || e.Output.NodeId == node.Id);
            document.RemoveNode(node);
            var reread = Reread(document);
            Assert.That(reread.FindNode(node.Id), Is.Null);
            Assert.That(node.Slots.All(s => reread.FindObject(s.Id) == null), Is.True, "its slot objects are gone");
            Assert.That(reread.Edges.Count, Is.EqualTo(edgesBefore - touching));
            Assert.That(reread.Diagnostics, Is.Empty, "no dangling reference is left behind");
            Assert.That(reread.UnownedObjects, Is.Empty);
        }

        /// <summary>Removing a connected chain at once leaves what removing its nodes one by one leaves, byte for byte.</summary>
        [Test]
        public void RemovingNodesTogetherEqualsOneByOne()
        {
            var together = Load(Hologram);
            var chain = together.Nodes.Where(n => n.Kind == NodeKind.Regular && together.Edges.Any(e => e.Output.NodeId == n.Id)).Take(6).ToList();
            Assert.That(chain.Count, Is.EqualTo(6));
            together.RemoveNodes(chain);
            var apart = Load(Hologram);
            foreach (var node in chain) apart.RemoveNode(apart.FindNode(node.Id)!);
            Assert.That(together.ToText(), Is.EqualTo(apart.ToText()));
            var reread = Reread(together);
            Assert.That(chain.All(n => reread.FindNode(n.Id) == null), Is.True);
            Assert.That(reread.Diagnostics, Is.Empty, "no dangling reference is left behind");
        }

        /// <summary>
        /// The edge into each input and what is downstream of each node, found through the document's
        /// indexes, agree with its edges after every kind of edit.
        /// </summary>
        [Test]
        public void EdgeIndexesFollowEdits()
        {
            var document = Load(Hologram);
            void Agrees(string after)
            {
                foreach (var slot in document.Nodes.SelectMany(n => n.Slots).Where(s => s.Direction == SlotDirection.Input))
                    Assert.That(document.EdgeInto(slot.Reference), Is.SameAs(document.Edges.FirstOrDefault(e => e.Input.Equals(slot.Reference))), $"{slot} after {after}");
                foreach (var node in document.Nodes)
                {
                    var downstream = new HashSet<string> { node.Id };
                    for (bool grew = true; grew;)
                    {
                        grew = false;
                        foreach (var edge in document.Edges)
                            if (downstream.Contains(edge.Output.NodeId) && downstream.Add(edge.Input.NodeId)) grew = true;
                    }
                    foreach (var other in document.Nodes)
                        Assert.That(document.Reaches(node.Id, other.Id), Is.EqualTo(downstream.Contains(other.Id)), $"{node} reaches {other} after {after}");
                }
            }
            Agrees("reading");
            var fed = document.Edges.First(e => document.FindNode(e.Input.NodeId)!.Kind == NodeKind.Regular);
            document.Disconnect(fed);
            Assert.That(document.EdgeInto(fed.Input), Is.Null);
            Agrees("a disconnect");
            document.Connect(document.FindSlot(fed.Output)!, document.FindSlot(fed.Input)!);
            Agrees("a connect");
            var replacing = document.Edges.First(e => !e.Output.Equals(fed.Output) && e.Output.NodeId != fed.Input.NodeId);
            var input = document.FindSlot(fed.Input)!;
            if (!document.Reaches(input.Node.Id, replacing.Output.NodeId)) document.Connect(document.FindSlot(replacing.Output)!, input);
            Agrees("a connect replacing an edge");
            document.RemoveNode(document.FindNode(fed.Output.NodeId)!);
            Agrees("removing a node");
            Assert.That(Reread(document).Edges.Count, Is.EqualTo(document.Edges.Count));
        }

        [Test]
        public void AddingAPropertyListsItInTheDefaultCategory()
        {
            var document = Load(Hologram);
            var spec = new PropertySpec("UnityEditor.ShaderGraph.Internal.Vector1ShaderProperty", "Speed", JsonNumber.FromFloat(2f));
            spec.Fields.Add(new KeyValuePair<string, JsonNode>("m_FloatType", JsonNumber.FromInteger(0)));
            var property = document.AddProperty(spec);
            Assert.That(property.ReferenceName, Is.EqualTo("_Speed_1"), "the graph already has a _Speed property");
            var reread = Reread(document);
            Assert.That(reread.Properties.Last().Id, Is.EqualTo(property.Id));
            Assert.That(reread.Properties.Last().SgVersion, Is.EqualTo(1));
            Assert.That(reread.Categories.Single(c => c.Name.Length == 0).ChildIds, Does.Contain(property.Id));
            Assert.That(reread.Diagnostics, Is.Empty);
        }

        [Test]
        public void SettingSlotsKeepsMatchingSlotsAndTheirEdges()
        {
            var document = Load(Hologram);
            document.Ids = new SeededIdSource(5);
            var node = document.Nodes.First(n => n.ShortTypeName == "AddNode");
            var kept = node.FindSlot(0)!;
            var fedBefore = document.EdgeInto(kept.Reference)?.Output;
            var outputEdges = document.EdgesFrom(node.FindSlot(2)!.Reference).Count;
            var specs = AddSpec(0, 0).Slots;
            // Slot 1 becomes a float, slot 2 stays, slot 0 stays; a new slot 3 appears.
            var retyped = new SlotSpec("UnityEditor.ShaderGraph.Vector1MaterialSlot", 1, "B", SlotDirection.Input, "B", StageCapability.All);
            retyped.Fields.Add(new KeyValuePair<string, JsonNode>("m_Value", JsonNumber.FromFloat(0)));
            var added = new SlotSpec("UnityEditor.ShaderGraph.Vector1MaterialSlot", 3, "C", SlotDirection.Input, "C", StageCapability.All);
            document.SetSlots(node, new List<SlotSpec> { specs[0], retyped, specs[2], added });

            var reread = Reread(document);
            var again = reread.FindNode(node.Id)!;
            Assert.That(again.Slots.Select(s => (s.SlotId, s.ShortTypeName)), Is.EqualTo(new[] {
                (0, "DynamicVectorMaterialSlot"), (1, "Vector1MaterialSlot"), (2, "DynamicVectorMaterialSlot"), (3, "Vector1MaterialSlot") }));
            Assert.That(again.FindSlot(0)!.Id, Is.EqualTo(kept.Id), "a slot of the same id and class keeps its object");
            Assert.That(reread.EdgeInto(again.FindSlot(0)!.Reference)?.Output, Is.EqualTo(fedBefore), "and its edge");
            Assert.That(reread.EdgesFrom(again.FindSlot(2)!.Reference).Count, Is.EqualTo(outputEdges));
            Assert.That(reread.Diagnostics, Is.Empty);
            Assert.That(reread.UnownedObjects, Is.Empty, "the replaced slot object is gone");

            document.SetSlots(node, new List<SlotSpec> { specs[0], specs[2] });
            var shrunk = Reread(document);
            Assert.That(shrunk.FindNode(node.Id)!.Slots.Select(s => s.SlotId), Is.EqualTo(new[] { 0, 2 }));
            Assert.That(shrunk.Diagnostics, Is.Empty, "edges of removed slots are removed with them");
        }

        [Test]
        public void SameSeedSameBytes()
        {
            string Edit()
            {
                var document = Load(Hologram);
                document.Ids = new SeededIdSource(7);
                var add = document.AddNode(AddSpec(-300, 50));
                document.Connect(add.FindSlot(2)!, document.OutputBlocks.First(b => b.Name == "SurfaceDescription.Emission").Slot);
                return document.ToText();
            }
            Assert.That(Edit(), Is.EqualTo(Edit()));
        }

        [Test]
        public void LegacySlotEditChangesOneLine()
        {
            var document = Load(LegacyFile);
            string before = document.ToText();
            var slot = document.Nodes.SelectMany(n => n.Slots).First(s => s.TypeName.EndsWith("Vector1MaterialSlot") && s.Direction == SlotDirection.Input);
            slot.SetValue(JsonNumber.FromFloat(0.75f));
            string after = document.ToText();
            var a = before.Split('\n');
            var b = after.Split('\n');
            Assert.That(b.Length, Is.EqualTo(a.Length));
            var differing = Enumerable.Range(0, a.Length).Where(i => a[i] != b[i]).ToList();
            Assert.That(differing.Count, Is.EqualTo(1), "only the JSONnodeData line of that node changes");
            Assert.That(b[differing[0]], Does.Contain("\\\\\\\"m_Value\\\\\\\": 0.75,"), "the slot value, escaped twice");
            var reread = Reread(document);
            Assert.That(((JsonNumber)reread.FindSlot(slot.Reference)!.Value!).Lexeme, Is.EqualTo("0.75"));
        }

        [Test]
        public void LegacyConnectAndRemove()
        {
            var document = Load(LegacyFile);
            var master = document.MasterNode!;
            var color = document.Nodes.First(n => n.ShortTypeName == "ColorNode");
            var input = master.Slots.First(s => s.Direction == SlotDirection.Input && document.EdgeInto(s.Reference) == null && !s.TypeName.Contains("Position"));
            document.Connect(color.Slots.First(s => s.Direction == SlotDirection.Output), input);
            var reread = Reread(document);
            Assert.That(reread.EdgeInto(input.Reference)!.Output.NodeId, Is.EqualTo(color.Id));
            Assert.That(reread.Diagnostics, Is.Empty);
            reread.RemoveNode(reread.FindNode(color.Id)!);
            var again = Reread(reread);
            Assert.That(again.FindNode(color.Id), Is.Null);
            Assert.That(again.Edges.Any(e => e.Output.NodeId == color.Id), Is.False);
            Assert.That(() => again.AddNode(AddSpec(0, 0)), Throws.InvalidOperationException.With.Message.Contains("legacy"));
        }
    }
}
