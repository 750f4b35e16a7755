#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Simulation;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Simulation
{
    /// <summary>Targets reachable by construction: a corpus seed edited by one mode's own operators, reproducibly.</summary>
    [TestFixture]
    public sealed class TargetEditorTests
    {
        private const string SeedPath = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";

        private static GraphDocument Seed() => GraphDocument.Load(Corpus.PathOf(SeedPath));

        private static TargetEditor Editor(SessionMode mode) =>
            new TargetEditor(BreedingSchemes.For(mode, NodeCatalog.Default, null, () => new[] { GraphDocument.Load(Corpus.SeedGraph) }), new GraphValidator(NodeCatalog.Default));

        [TestCase(SessionMode.Steady, 2)]
        [TestCase(SessionMode.Steady, 8)]
        [TestCase(SessionMode.Baseline, 2)]
        [TestCase(SessionMode.Baseline, 8)]
        public void ATargetIsAValidEditOfItsSeedThatTheSameGeneratorMakesAgain(SessionMode mode, int edits)
        {
            var seed = Seed();
            byte[] before = seed.ToBytes();
            var made = Editor(mode).Edit(seed, edits, 11);
            Assert.That(made, Is.Not.Null);
            var (graph, operations) = made!.Value;
            Assert.That(new GraphValidator(NodeCatalog.Default).IsValid(graph), Is.True);
            Assert.That(GraphFingerprint.Of(graph), Is.Not.EqualTo(GraphFingerprint.Of(seed)));
            Assert.That(seed.ToBytes(), Is.EqualTo(before), "the seed is not changed");
            Assert.That(operations.Count, Is.GreaterThanOrEqualTo(edits), "each edit is on record");
            var again = Editor(mode).Edit(Seed(), edits, 11)!.Value;
            Assert.That(again.Graph.ToBytes(), Is.EqualTo(graph.ToBytes()), "its own generator: the same seed makes the same target");
            Assert.That(again.Operations, Is.EqualTo(operations));
            Assert.That(Editor(mode).Edit(Seed(), edits, 12)!.Value.Graph.ToBytes(), Is.Not.EqualTo(graph.ToBytes()));
        }
    }
}
