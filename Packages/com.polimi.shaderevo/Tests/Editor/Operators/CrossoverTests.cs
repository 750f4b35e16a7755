#nullable enable
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Operators
{
    /// <summary>Subtree crossover between the seed and real graphs, lit with lit and lit with unlit.</summary>
    [TestFixture]
    public sealed class CrossoverTests
    {
        private static GraphDocument Seed() => GraphDocument.Load(Corpus.SeedGraph);

        private static string Shape(GraphDocument document, string block)
        {
            var genome = new GenomeView(document);
            var found = genome.Block(block);
            return found == null ? "" : string.Join(",", genome.Subtree(found).Select(n => n.ShortTypeName).OrderBy(t => t, StringComparer.Ordinal));
        }

        [TestCase("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph")]
        [TestCase("github-daniel-ilett-shader-graph-basics-2022-3/IntersectionGlow.shadergraph")]
        public void OffspringAreValidKeepTheirTargetAndExchangeWholeSubtrees(string other)
        {
            var a = Seed();
            var b = GraphDocument.Load(Corpus.PathOf(other));
            var crossover = new SubtreeCrossover(NodeCatalog.Default);
            var validator = new GraphValidator(NodeCatalog.Default);
            int exchanges = 0;
            for (int i = 0; i < 12; i++)
            {
                var (first, second, operations) = crossover.Cross(a, b, new Random(i));
                Assert.That(validator.Validate(first).Where(d => d.Severity == DiagnosticSeverity.Error), Is.Empty, string.Join("; ", operations));
                Assert.That(validator.Validate(second).Where(d => d.Severity == DiagnosticSeverity.Error), Is.Empty, string.Join("; ", operations));
                Assert.That(first.Targets.Single().SubTarget!.TypeName, Is.EqualTo(a.Targets.Single().SubTarget!.TypeName), "each offspring keeps its own parent's target");
                Assert.That(second.Targets.Single().SubTarget!.TypeName, Is.EqualTo(b.Targets.Single().SubTarget!.TypeName));
                foreach (var block in new GenomeView(a).Blocks.Select(x => x.Name))
                {
                    bool exchanged = operations.Any(o => o.Contains(" " + block + " "));
                    Assert.That(Shape(first, block), Is.EqualTo(exchanged ? Shape(b, block) : Shape(a, block)), $"#{i} {block} of the first offspring");
                    if (new GenomeView(b).Block(block) != null)
                        Assert.That(Shape(second, block), Is.EqualTo(exchanged ? Shape(a, block) : Shape(b, block)), $"#{i} {block} of the second offspring");
                }
                exchanges += operations.Count;
            }
            Assert.That(exchanges, Is.GreaterThan(5), "subtrees are exchanged");
            var again = crossover.Cross(a, b, new Random(3));
            var once = crossover.Cross(a, b, new Random(3));
            Assert.That(again.First.ToText(), Is.EqualTo(once.First.ToText()), "the same seed gives the same bytes");
        }

        // A lit graph whose Base Color goes through a Boolean keyword node (vertex colors on or off).
        private const string KeywordGraph = "github-nmcguinness-GD_IntroToShaderGraph/Vertex Painting - Albedo and Normal.shadergraph";

        [Test]
        public void KeywordSubtreesBringTheirKeyword()
        {
            var a = Seed();
            var b = GraphDocument.Load(Corpus.PathOf(KeywordGraph));
            var keyword = b.Keywords.Single();
            var crossover = new SubtreeCrossover(NodeCatalog.Default);
            var validator = new GraphValidator(NodeCatalog.Default);
            int moved = 0;
            for (int i = 0; i < 16; i++)
            {
                var (first, _, operations) = crossover.Cross(a, b, new Random(i));
                var keywordNodes = first.Nodes.Where(n => n.Kind == NodeKind.Keyword).ToList();
                if (keywordNodes.Count == 0) continue;
                moved++;
                Assert.That(validator.Validate(first).Where(d => d.Severity == DiagnosticSeverity.Error), Is.Empty, string.Join("; ", operations));
                var copied = first.Keywords.Single();
                Assert.That(copied.ReferenceName, Is.EqualTo(keyword.ReferenceName));
                Assert.That(copied.Id, Is.Not.EqualTo(keyword.Id), "fresh ids");
                Assert.That(keywordNodes.All(n => n.KeywordId == copied.Id), Is.True, "the copied nodes use the copied keyword");
                Assert.That(first.Categories.Any(c => c.Json["m_ChildObjectList"]!.ToString().Contains(copied.Id)), Is.True, "listed on the blackboard");
                var reread = GraphDocument.Parse(first.ToText(), first.FilePath);
                Assert.That(reread.Keywords.Single().ReferenceName, Is.EqualTo(keyword.ReferenceName));
                Assert.That(reread.Diagnostics.Where(d => d.Severity == DiagnosticSeverity.Error), Is.Empty);
            }
            Assert.That(moved, Is.GreaterThan(0), "some crossover moved the keyword subtree into the seed's offspring");
        }

        [Test]
        public void AKeywordClashingWithADifferentOneStaysHome()
        {
            var a = GraphDocument.Load(Corpus.PathOf(KeywordGraph));
            // The same graph with its keyword made a multi-compile keyword: same reference name, other definition.
            var b = GraphDocument.Parse(a.ToText(), "Other.shadergraph");
            var keyword = b.Keywords.Single();
            keyword.Json.Set("m_KeywordDefinition", Polimi.ShaderEvo.Core.Json.JsonNumber.FromInteger(1 - (int)((Polimi.ShaderEvo.Core.Json.JsonNumber)keyword.Json["m_KeywordDefinition"]!).ToDouble()));
            b = GraphDocument.Parse(b.ToText(), "Other.shadergraph");
            var crossover = new SubtreeCrossover(NodeCatalog.Default);
            var genome = new GenomeView(a);
            var withKeyword = genome.Blocks.Where(x => genome.Subtree(x).Any(n => n.Kind == NodeKind.Keyword)).Select(x => x.Name).ToList();
            Assert.That(withKeyword, Is.Not.Empty);
            for (int i = 0; i < 16; i++)
            {
                var (first, second, operations) = crossover.Cross(a, b, new Random(i));
                foreach (var block in withKeyword)
                    Assert.That(operations.Any(o => o.Contains(" " + block + " ")), Is.False, $"#{i}: {block} was exchanged");
                Assert.That(first.Keywords.Count, Is.EqualTo(1));
                Assert.That(second.Keywords.Count, Is.EqualTo(1));
            }
        }
    }
}
