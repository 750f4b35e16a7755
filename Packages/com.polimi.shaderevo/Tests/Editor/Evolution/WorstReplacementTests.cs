#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Evolution
{
    /// <summary>The lowest-scored replacement: the votes decide who leaves, and it never removes an elite, a parent or the best-scored member.</summary>
    [TestFixture]
    public sealed class WorstReplacementTests
    {
        /// <summary>A population of <paramref name="size"/> records with scores and saves drawn from <paramref name="draw"/>.</summary>
        private static List<Individual> Members(int size, Random draw)
        {
            var members = new List<Individual>();
            for (int id = 1; id <= size; id++)
            {
                var member = new Individual(id, null, Array.Empty<int>(), new[] { "test" }, 0);
                for (int v = draw.Next(4); v > 0; v--) member.Rate(draw.Next(2) == 0 ? Vote.Up : Vote.Down);
                if (draw.Next(6) == 0) member.AddSavedTo("Assets/elite.shadergraph");
                members.Add(member);
            }
            return members;
        }

        [Test]
        public void ItNeverRemovesAnEliteAParentOrTheBestScoredMember()
        {
            var draw = new Random(11);
            int checkedCases = 0;
            for (int round = 0; round < 400; round++)
            {
                var members = Members(4 + draw.Next(9), draw);
                var keep = new HashSet<int>(members.OrderBy(_ => draw.Next()).Take(draw.Next(3)).Select(m => m.Id));
                int room = WorstReplacement.Removable(members, keep);
                if (room < 1) continue;
                int count = 1 + draw.Next(room);
                var removed = new WorstReplacement().ChooseRemoved(members, keep, count, new SessionRandom(round));
                var left = members.Except(removed).ToList();
                Assert.That(removed.Count, Is.EqualTo(count));
                Assert.That(removed.Any(r => r.Saved || keep.Contains(r.Id)), Is.False, "no elite, no parent");
                Assert.That(left.Max(m => m.Score), Is.EqualTo(members.Max(m => m.Score)), "the best-scored member stays");
                var stayingCandidates = left.Where(m => !m.Saved && !keep.Contains(m.Id)).ToList();
                if (stayingCandidates.Count > 0)
                    Assert.That(removed.Max(r => r.Score), Is.LessThanOrEqualTo(stayingCandidates.Min(m => m.Score)), "the lowest-scored leave first");
                checkedCases++;
            }
            Assert.That(checkedCases, Is.GreaterThan(300));
        }

        [Test]
        public void TiesAreBrokenByTheSessionGenerator()
        {
            var members = Enumerable.Range(1, 8).Select(id => new Individual(id, null, Array.Empty<int>(), new[] { "test" }, 0)).ToList();
            var chosen = new HashSet<string>();
            for (int seed = 1; seed <= 20; seed++)
            {
                var once = new WorstReplacement().ChooseRemoved(members, new HashSet<int>(), 2, new SessionRandom(seed)).Select(m => m.Id).ToList();
                var again = new WorstReplacement().ChooseRemoved(members, new HashSet<int>(), 2, new SessionRandom(seed)).Select(m => m.Id).ToList();
                Assert.That(again, Is.EqualTo(once), "the same generator state, the same choice");
                chosen.Add(string.Join(",", once));
            }
            Assert.That(chosen.Count, Is.GreaterThan(5), "equal scores: the generator decides who leaves");
        }

        [Test]
        public void ADownVotedMemberLeavesFirstAndTooFewCandidatesIsAClearError()
        {
            var members = Enumerable.Range(1, 5).Select(id => new Individual(id, null, Array.Empty<int>(), new[] { "test" }, 0)).ToList();
            members[2].Rate(Vote.Down);
            members[4].Rate(Vote.Up);
            var removed = new WorstReplacement().ChooseRemoved(members, new HashSet<int> { 1 }, 1, new SessionRandom(3));
            Assert.That(removed.Single().Id, Is.EqualTo(3));
            Assert.That(WorstReplacement.Removable(members, new HashSet<int> { 1 }), Is.EqualTo(3), "5 members: a parent and the best-scored stay");
            var error = Assert.Throws<EvolutionException>(() => new WorstReplacement().ChooseRemoved(members, new HashSet<int> { 1 }, 4, new SessionRandom(3)))!;
            Assert.That(error.Message, Does.Contain("only 3 individuals may be removed"));
        }

        [Test]
        public void ASessionWithWorstReplacementKeepsElitesParentsAndTheBest()
        {
            using var temp = new TempFolder("worst");
            var settings = new EvolutionSettings { PopulationSize = 7, RngSeed = 2, Steady = { Replacement = ReplacementRule.Worst, LookCheck = false } };
            var session = EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph });
            session.SaveElite(4, temp["Assets"]);
            var votes = new Random(5);
            for (int step = 0; step < 12; step++)
            {
                var member = session.Members[votes.Next(session.Members.Count)];
                session.Rate(member.Id, votes.Next(3) == 0 ? Vote.Down : Vote.Up);
                var before = session.Members.ToDictionary(m => m.Id, m => (m.Score, m.Saved));
                int best = before.Values.Max(v => v.Score);
                var outcome = step % 3 == 2 ? session.BreedLike(session.Members[votes.Next(session.Members.Count)].Id) : session.Breed();
                Assert.That(outcome.Removed.Any(id => before[id].Saved || outcome.Parents.Contains(id)), Is.False, $"step {outcome.Step}: no elite or parent leaves");
                Assert.That(session.Members.Where(m => before.ContainsKey(m.Id)).Max(m => m.Score), Is.EqualTo(best), $"step {outcome.Step}: the best score stays");
                var stayed = before.Keys.Where(id => session.Members.Any(m => m.Id == id) && !before[id].Saved && !outcome.Parents.Contains(id)).ToList();
                if (stayed.Count > 0)
                    Assert.That(outcome.Removed.Max(id => before[id].Score), Is.LessThanOrEqualTo(stayed.Min(id => before[id].Score)), $"step {outcome.Step}: the lowest-scored left");
            }
            Assert.That(session.Member(4).Saved, Is.True);
        }
    }
}
