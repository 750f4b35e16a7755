#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Crossover of two graphs: for blocks chosen at random, the whole subtrees that feed them are
    /// exchanged, copied with fresh ids (nodes a subtree shares with other blocks are copied, the
    /// originals stay where they are still used). Each offspring keeps its own parent's target; a block
    /// its target does not use is not exchanged. Property nodes bring their property along (a
    /// property of the same reference name and type already on the blackboard is reused), and keyword
    /// nodes their keyword (an identical keyword already there is reused; a subtree whose keyword
    /// clashes with a different one of the same reference name stays home). Dropdowns exist only in
    /// sub-graphs, which are not crossed.
    /// </summary>
    public sealed class SubtreeCrossover
    {
        private readonly GraphValidator validator;

        /// <summary>A crossover validating offspring with <paramref name="catalog"/>.</summary>
        public SubtreeCrossover(NodeCatalog catalog) => validator = new GraphValidator(catalog);

        /// <summary>Two offspring of <paramref name="a"/> and <paramref name="b"/> (which are not changed), and what was exchanged.</summary>
        public (GraphDocument First, GraphDocument Second, IReadOnlyList<string> Operations) Cross(GraphDocument a, GraphDocument b, Random random)
        {
            var genomeA = new GenomeView(a);
            var genomeB = new GenomeView(b);
            var blocks = genomeA.Blocks.Select(x => x.Name).Intersect(genomeB.Blocks.Select(x => x.Name))
                .Where(name => BlockDescriptors.IsUsed(a, name) != false && BlockDescriptors.IsUsed(b, name) != false)
                .Where(name => Movable(genomeA, name, b) && Movable(genomeB, name, a))
                .Where(name => genomeA.Subtree(genomeA.Block(name)!).Count + genomeB.Subtree(genomeB.Block(name)!).Count > 0)
                .ToList();
            var chosen = blocks.Where(_ => random.Next(2) == 0).ToList();
            if (chosen.Count == 0 && blocks.Count > 0) chosen.Add(blocks[random.Next(blocks.Count)]);
            var first = GraphEdits.Copy(a, random);
            var second = GraphEdits.Copy(b, random);
            var operations = new List<string>();
            foreach (var name in chosen)
            {
                var trialFirst = GraphEdits.Copy(first, random);
                var trialSecond = GraphEdits.Copy(second, random);
                Exchange(trialFirst, b, name);
                Exchange(trialSecond, a, name);
                var rereadFirst = GraphDocument.Parse(trialFirst.ToText(), trialFirst.FilePath);
                var rereadSecond = GraphDocument.Parse(trialSecond.ToText(), trialSecond.FilePath);
                if (!validator.IsValid(rereadFirst) || !validator.IsValid(rereadSecond)) continue;
                first = rereadFirst;
                second = rereadSecond;
                operations.Add($"crossover: exchanged the subtrees feeding {name} ({genomeA.Subtree(genomeA.Block(name)!).Count} and {genomeB.Subtree(genomeB.Block(name)!).Count} nodes)");
            }
            return (first, second, operations);
        }

        /// <summary>Whether the subtree feeding <paramref name="block"/> in <paramref name="donor"/> can be copied into <paramref name="child"/>.</summary>
        private static bool Movable(GenomeView donor, string block, GraphDocument child) =>
            donor.Subtree(donor.Block(block)!).All(n =>
                n.Kind == NodeKind.Regular || n.Kind == NodeKind.SubGraph || n.Kind == NodeKind.Property
                || (n.Kind == NodeKind.Keyword && donor.Document.FindInput(n.KeywordId ?? "") is ShaderInput keyword && KeywordFits(keyword, child)));

        /// <summary>Whether <paramref name="child"/> has an identical keyword, or no input of that reference name.</summary>
        private static bool KeywordFits(ShaderInput keyword, GraphDocument child)
        {
            var named = child.FindInputByReferenceName(keyword.ReferenceName);
            return named == null || IsSameKeyword(named, keyword);
        }

        /// <summary>Same type and definition (entries, scope, default, ...): everything but the ids.</summary>
        private static bool IsSameKeyword(ShaderInput x, ShaderInput y)
        {
            if (x.Kind != ShaderInputKind.Keyword || x.TypeName != y.TypeName) return false;
            return Definition(x) == Definition(y);
        }

        private static string Definition(ShaderInput input)
        {
            var json = (JsonObject)input.Json.Clone();
            json.Remove("m_ObjectId");
            json.Remove("m_Guid");
            return JsonPrinter.Print(json, 0, "\n");
        }

        /// <summary>Replaces what feeds block <paramref name="name"/> in <paramref name="child"/> by a copy of what feeds it in <paramref name="donor"/>.</summary>
        private static void Exchange(GraphDocument child, GraphDocument donor, string name)
        {
            var genome = new GenomeView(child);
            var block = genome.Block(name)!;
            var old = new HashSet<string>(genome.Subtree(block).Select(n => n.Id));
            if (child.EdgeInto(block.Slot.Reference) is GraphEdge feed) child.Disconnect(feed);
            GraphEdits.RemoveOrphans(child, old);

            var donorGenome = new GenomeView(donor);
            var donorBlock = donorGenome.Block(name)!;
            var subtree = donorGenome.Subtree(donorBlock);
            if (subtree.Count == 0)
            {
                block.Slot.SetValue(donorBlock.Slot.Value!.Clone());
                return;
            }
            // Place the copy below everything the child has, keeping the donor's arrangement.
            float bottom = child.Nodes.Where(n => n.Kind != NodeKind.Block).Select(n => n.Position.Y).DefaultIfEmpty(0).Max() + 400;
            float top = subtree.Min(n => n.Position.Y);
            var copies = new Dictionary<string, GraphNode>(StringComparer.Ordinal);
            foreach (var node in subtree)
            {
                var copy = NodeCopier.Copy(node, child, node.Position.X, node.Position.Y - top + bottom);
                if (node.Kind == NodeKind.Property && donor.FindInput(node.PropertyId ?? "") is ShaderInput property)
                    copy.SetSetting("m_Property", MultiJsonObjects.Reference(PropertyIn(child, property).Id));
                if (node.Kind == NodeKind.Keyword && donor.FindInput(node.KeywordId ?? "") is ShaderInput keyword)
                    copy.SetSetting("m_Keyword", MultiJsonObjects.Reference(KeywordIn(child, keyword).Id));
                copies[node.Id] = copy;
            }
            foreach (var edge in donor.Edges)
            {
                if (!copies.TryGetValue(edge.Output.NodeId, out var from)) continue;
                if (copies.TryGetValue(edge.Input.NodeId, out var to)) child.Connect(from.FindSlot(edge.Output.SlotId)!, to.FindSlot(edge.Input.SlotId)!);
                else if (edge.Input.NodeId == donorBlock.Node.Id) child.Connect(from.FindSlot(edge.Output.SlotId)!, block.Slot);
            }
        }

        /// <summary>The child's keyword identical to <paramref name="keyword"/>, copied over when there is none (<see cref="KeywordFits"/> holds).</summary>
        private static ShaderInput KeywordIn(GraphDocument child, ShaderInput keyword) =>
            child.Keywords.FirstOrDefault(k => IsSameKeyword(k, keyword)) ?? child.CopyInput(keyword);

        /// <summary>
        /// The child's property matching <paramref name="property"/> (same reference name and type);
        /// else a copy of it, renamed from its display name when its reference name is taken.
        /// </summary>
        private static ShaderInput PropertyIn(GraphDocument child, ShaderInput property)
        {
            var named = child.FindInputByReferenceName(property.ReferenceName);
            if (named != null && named.Kind == ShaderInputKind.Property && named.TypeName == property.TypeName) return named;
            if (named == null) return child.CopyInput(property);
            var spec = new PropertySpec(property.TypeName, property.DisplayName, property.Value?.Clone() ?? new JsonString("")) { Exposed = property.Exposed };
            bool own = false;
            foreach (var member in property.Json.Members)
            {
                if (own) spec.Fields.Add(new KeyValuePair<string, JsonNode>(member.Key, member.Value.Clone()));
                own |= member.Key == "m_Value";
            }
            return child.AddProperty(spec);
        }
    }
}
