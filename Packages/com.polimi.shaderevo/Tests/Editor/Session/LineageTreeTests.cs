#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Session
{
    /// <summary>Lineage reaches back to the seed through removed ancestors, with the operations on the way.</summary>
    [TestFixture]
    public sealed class LineageTreeTests
    {
        [Test]
        public void TheTreeReachesTheSeedThroughRemovedAncestors()
        {
            using var temp = new TempFolder("lineage");
            var session = EvolutionSession.Create(temp["session"], new EvolutionSettings { PopulationSize = 4, RngSeed = 4 }, new[] { Corpus.SeedGraph });
            for (int i = 0; i < 8; i++) session.Breed();
            var youngest = session.Members.OrderByDescending(m => m.Id).First();
            string tree = LineageTree.Render(session.Records, session.Members.Select(m => m.Id).ToList(), youngest.Id);
            var lines = tree.Split('\n');
            Assert.That(lines[0], Does.StartWith($"#{youngest.Id} (born in step 8"));
            Assert.That(tree, Does.Contain("crossover of #"));
            Assert.That(tree, Does.Contain("removed"), "removed ancestors are still shown");
            Assert.That(tree, Does.Contain("#1 (born in step 0").And.Contain("seed "), "down to the seed");
            foreach (var ancestor in youngest.Parents) Assert.That(tree, Does.Contain($"─ #{ancestor} "));
            // Every operation of the youngest is printed under it.
            foreach (var operation in youngest.Operations) Assert.That(tree, Does.Contain(operation));
            Assert.That(lines.Length, Is.LessThan(session.Records.Sum(r => r.Operations.Count + 1) + 2), "each ancestor's story is told once");
        }
    }
}
