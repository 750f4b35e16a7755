#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Operators
{
    /// <summary>The jitter of every constant: it moves only constants, all the unlocked ones, and its step follows the 1/5 rule on the votes.</summary>
    [TestFixture]
    public sealed class JitterConstantsTests
    {
        private const string Hologram = "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph";

        /// <summary>Every leaf of <paramref name="document"/>'s genome once, in the genome's order, with the value it holds as text.</summary>
        private static List<(string Where, string Value)> LeafValues(GraphDocument document)
        {
            var genome = new GenomeView(document);
            var seen = new HashSet<(object, string)>();
            return genome.Blocks.SelectMany(b => genome.Leaves(b).Select(l => (Block: b, Leaf: l)))
                .Where(p => seen.Add((p.Leaf.Owner, p.Leaf.Key)))
                .Select(p => ($"{p.Block.ShortName}: {p.Leaf.Description}", p.Leaf.Value.ToString() ?? "")).ToList();
        }

        [TestCase(MutationStrength.Medium)]
        [TestCase(MutationStrength.High)]
        public void OnlyConstantsChangeAndEveryUnlockedOneMoves(MutationStrength strength)
        {
            var parent = GraphDocument.Load(Corpus.PathOf(Hologram));
            var mutator = new Mutator(new IMutation[] { new JitterConstantsMutation() }, NodeCatalog.Default);
            var (unchanged, _) = mutator.Mutate(parent, 0, strength, new Random(1));
            for (int seed = 0; seed < 5; seed++)
            {
                var (child, operations) = mutator.Mutate(parent, 1, strength, new Random(seed));
                Assert.That(operations.Single(), Does.StartWith(JitterConstantsMutation.RecordName + ": "));
                Assert.That(GraphStructure.WithoutConstants(child), Is.EqualTo(GraphStructure.WithoutConstants(unchanged)), "no node, edge, setting or anything but a constant changes");
                var before = LeafValues(unchanged);
                var after = LeafValues(child);
                Assert.That(after.Select(a => a.Where), Is.EqualTo(before.Select(b => b.Where)));
                int moved = before.Zip(after, (b, a) => b.Value != a.Value).Count(m => m);
                Assert.That(moved, Is.GreaterThan(1), "several constants move in one mutation");
                var candidates = PerturbConstantMutation.Candidates(new MutationContext(unchanged.Copy(), NodeCatalog.Default, strength, new Random(0)));
                Assert.That(moved, Is.EqualTo(candidates.Count), "every constant a constant mutation may move, moves");
            }
        }

        [Test]
        public void LockedBlocksKeepTheirConstants()
        {
            var parent = GraphDocument.Load(Corpus.PathOf(Hologram));
            var unlockedBlocks = new GenomeView(parent).Blocks.Select(b => b.ShortName).ToList();
            var locks = new BlockLocks(unlockedBlocks.Where(n => n != "Emission"));
            var mutator = new Mutator(new IMutation[] { new JitterConstantsMutation() }, NodeCatalog.Default);
            var (unchanged, _) = mutator.Mutate(parent, 0, MutationStrength.High, new Random(1));
            var (child, operations) = mutator.Mutate(parent, 1, MutationStrength.High, new Random(3), locks);
            var before = LeafValues(unchanged);
            var after = LeafValues(child);
            var changed = before.Zip(after, (b, a) => (b.Where, Changed: b.Value != a.Value)).Where(p => p.Changed).Select(p => p.Where).ToList();
            Assert.That(changed, Is.Not.Empty, "Emission's constants move: " + string.Join("; ", operations));
            Assert.That(changed, Has.All.StartWith("Emission: "), "only the unlocked block's constants move");
        }

        private static Individual Offspring(int id, bool jittered) =>
            new Individual(id, null, new[] { 1, 2 }, jittered ? new[] { "crossover", JitterConstantsMutation.RecordName + ": 3 constants at 0.5x" } : new[] { "perturb constant: x 1 -> 2" }, 1);

        [Test]
        public void TheStepGrowsAfterAnUpShrinksAfterADownAndHoldsAtOneUpInFive()
        {
            var jittered = Offspring(3, true);
            var other = Offspring(4, false);
            var records = new[] { jittered, other };
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial));
            jittered.Rate(Vote.Up);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial * 1.5).Within(1e-12), "an up on a jittered offspring: x1.5");
            jittered.Rate(Vote.Down);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial * 1.5 * Math.Pow(1.5, -0.25)).Within(1e-12), "a down: x1.5^(-1/4)");
            for (int i = 0; i < 3; i++) jittered.Rate(Vote.Down);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial).Within(1e-12), "one up in five votes: the step holds");
            other.Rate(Vote.Up);
            other.Rate(Vote.Up);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial).Within(1e-12), "votes on offspring the jitter did not make do not count");
            for (int i = 0; i < 40; i++) jittered.Rate(Vote.Down);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Smallest), "kept above the smallest step");
            jittered.Rate(Vote.Clear);
            Assert.That(JitterStep.Of(records), Is.EqualTo(JitterStep.Initial), "clearing the votes takes their effect back");
        }

        [Test]
        public void ASessionJittersOnlyWhenAskedAndKeepsTheSettingAndTheStepAcrossReopenAndUndo()
        {
            using var temp = new TempFolder("jitter");
            var settings = new EvolutionSettings { PopulationSize = 6, RngSeed = 5, MutationsPerOffspring = 3 };
            var plain = EvolutionSession.Create(temp["plain"], settings, new[] { Corpus.SeedGraph });
            for (int i = 0; i < 4; i++) plain.Breed();
            Assert.That(plain.Records.Where(JitterStep.Jittered), Is.Empty, "off by default");
            Assert.That(System.IO.File.ReadAllText(System.IO.Path.Combine(plain.Folder, "population.json")), Does.Not.Contain("jitterConstants"));

            settings.Steady.JitterConstants = true;
            var session = EvolutionSession.Create(temp["jitter"], settings, new[] { Corpus.SeedGraph });
            Individual? jittered = null;
            for (int i = 0; i < 12 && jittered == null; i++)
            {
                var outcome = session.Breed();
                jittered = outcome.Added.Select(session.Member).FirstOrDefault(JitterStep.Jittered);
            }
            Assert.That(jittered, Is.Not.Null, "the jitter is in the mix");
            session.Rate(jittered!.Id, Vote.Up);
            double grown = JitterStep.Of(session.Records);
            Assert.That(grown, Is.EqualTo(JitterStep.Initial * JitterStep.Grow).Within(1e-12));
            var reopened = EvolutionSession.Open(session.Folder);
            Assert.That(reopened.Settings.Steady.JitterConstants, Is.True);
            Assert.That(JitterStep.Of(reopened.Records), Is.EqualTo(grown), "the step is the session's: reopening gives it back");
            reopened.Breed();
            reopened.Undo();
            Assert.That(JitterStep.Of(reopened.Records), Is.EqualTo(grown), "undoing a later step keeps the vote and so the step");
        }
    }
}
