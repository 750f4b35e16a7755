#nullable enable
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Session
{
    /// <summary>The acceptance run: 50 scripted steps from a corpus seed.</summary>
    [TestFixture]
    public sealed class ScriptedSessionTests
    {
        // A URP Lit graph Unity 2022.3 wrote (23 nodes, properties, stock nodes only).
        private const string Seed = "github-alansley-UnityShaderGraphDemos/ForceFieldIntersection.shadergraph";

        private static bool IsStock(GraphNode node) =>
            node.Kind == NodeKind.Block || node.Kind == NodeKind.Property || node.Kind == NodeKind.Keyword || NodeCatalog.Default.Find(node.TypeName) != null;

        /// <summary>
        /// The script: rate by a fixed rule, breed (user-chosen parents every fifth step, else by
        /// tournament), save an elite every tenth step, undo every seventh step (and check it).
        /// </summary>
        private static string Run(string root, bool check)
        {
            var validator = new GraphValidator(NodeCatalog.Default);
            var settings = new EvolutionSettings { PopulationSize = 10, RngSeed = 50, Strength = Polimi.ShaderEvo.Core.Operators.MutationStrength.High };
            var session = EvolutionSession.Create(Path.Combine(root, "session"), settings, new[] { Corpus.PathOf(Seed) });
            var saved = new Dictionary<string, byte[]>();
            var savedIds = new HashSet<int>();
            for (int step = 1; session.Step < 50; step++)
            {
                foreach (var member in session.Members.Where(m => m.Born == session.Step && session.Step > 0))
                    session.Rate(member.Id, member.Document!.Nodes.Count % 2 == 0 ? Vote.Up : Vote.Down);
                var before = check ? TempFolder.Snapshot(Path.Combine(session.Folder, "population")) : null;
                string membersBefore = string.Join(",", session.Members.Select(m => $"{m.Id}:{m.Score}"));
                var parents = step % 5 == 0 ? session.Members.OrderByDescending(m => m.Score).ThenBy(m => m.Id).Take(2).Select(m => m.Id).ToArray() : null;
                var outcome = session.Breed(parents);
                if (step % 7 == 0)
                {
                    session.Undo();
                    if (check)
                    {
                        Assert.That(string.Join(",", session.Members.Select(m => $"{m.Id}:{m.Score}")), Is.EqualTo(membersBefore), $"undo of step {outcome.Step}");
                        Assert.That(TempFolder.Difference(before!, TempFolder.Snapshot(Path.Combine(session.Folder, "population"))), Is.Null, $"undo of step {outcome.Step}");
                    }
                    session.Breed(parents);
                }
                if (session.Step % 10 == 0)
                {
                    var elite = session.Members.OrderByDescending(m => m.Score).ThenBy(m => m.Id).First(m => !m.Saved);
                    string path = session.SaveElite(elite.Id, Path.Combine(root, "Assets"));
                    saved[path] = File.ReadAllBytes(path);
                    savedIds.Add(elite.Id);
                }
                if (!check) continue;
                Assert.That(session.Members.Count, Is.EqualTo(10), $"step {session.Step}: the population size is constant");
                Assert.That(savedIds.All(id => session.Members.Any(m => m.Id == id)), Is.True, $"step {session.Step}: no saved elite was removed");
                foreach (var file in saved) Assert.That(File.ReadAllBytes(file.Key), Is.EqualTo(file.Value), "saved files stay intact");
            }
            if (check)
            {
                Assert.That(saved.Count, Is.EqualTo(5), "an elite saved every tenth step");
                var reopened = EvolutionSession.Open(session.Folder);
                foreach (var member in reopened.Members)
                {
                    Assert.That(validator.Validate(member.Document!).Where(d => d.Severity == DiagnosticSeverity.Error), Is.Empty, $"#{member.Id}");
                    Assert.That(member.Document!.Nodes.All(IsStock), Is.True, $"#{member.Id}: stock nodes only");
                }
                Assert.That(reopened.Records.Count, Is.GreaterThan(100), "removed individuals stay on record");
            }
            return root;
        }

        [Test]
        public void FiftyStepsKeepEveryPromiseAndReproduceByteForByte()
        {
            var seed = GraphDocument.Load(Corpus.PathOf(Seed));
            Assert.That(seed.Nodes.All(IsStock), Is.True, "a stock-only seed");
            using var temp = new TempFolder("fifty");
            var first = TempFolder.Snapshot(Run(temp["a"], true));
            var second = TempFolder.Snapshot(Run(temp["b"], false));
            Assert.That(TempFolder.Difference(first, second), Is.Null, "the same seed and commands give the same folder");
        }
    }
}
