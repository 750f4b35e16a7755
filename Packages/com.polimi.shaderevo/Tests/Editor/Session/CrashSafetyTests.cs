#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Session
{
    /// <summary>
    /// Actions interrupted before each of their changes on disk (as a crash or kill would): the
    /// session reopens, in the state before or after the action, with every earlier individual.
    /// </summary>
    [TestFixture]
    public sealed class CrashSafetyTests
    {
        private sealed class Crash : Exception { }

        private static EvolutionSettings Settings => new EvolutionSettings { PopulationSize = 6, RngSeed = 21 };

        /// <summary>Members, votes and step of a session, to compare states.</summary>
        private static string State(EvolutionSession session) =>
            $"step {session.Step}: " + string.Join(" ", session.Members.Select(m => $"{m.Id}:{m.Score}:{(m.Saved ? "s" : "")}"));

        /// <summary>
        /// Runs <paramref name="action"/> on a fresh session copy, interrupted before its k-th change
        /// for every k, and checks each reopened session.
        /// </summary>
        private static void InterruptEverywhere(Action<EvolutionSession> prepare, Action<EvolutionSession, string> action, EvolutionSettings? settings = null)
        {
            settings ??= Settings;
            using var temp = new TempFolder("crash");
            var reference = EvolutionSession.Create(temp["reference"], settings, new[] { Corpus.SeedGraph });
            prepare(reference);
            string before = State(reference);
            var earlier = reference.Records.Select(r => r.Id).ToList();
            int changes = 0;
            reference.Store.BeforeChange = _ => changes++;
            action(reference, temp["assets-reference"]);
            reference.Store.BeforeChange = null;
            string after = State(reference);
            var later = reference.Records.Select(r => r.Id).ToList();
            Assert.That(changes, Is.GreaterThan(0));
            Assert.That(after, Is.Not.EqualTo(before));

            for (int k = 1; k <= changes; k++)
            {
                string folder = temp[$"run{k}"];
                var session = EvolutionSession.Create(folder, settings, new[] { Corpus.SeedGraph });
                prepare(session);
                int seen = 0;
                string stoppedAt = "";
                session.Store.BeforeChange = what =>
                {
                    if (++seen == k)
                    {
                        stoppedAt = what;
                        throw new Crash();
                    }
                };
                Assert.Throws<Crash>(() => action(session, temp[$"assets{k}"]));
                // A crash can also leave a temporary file that was being written.
                File.WriteAllText(Path.Combine(folder, "population", ".individual-0099.shadergraph.1234abcd.tmp"), "half");
                var reopened = EvolutionSession.Open(folder);
                string state = State(reopened);
                Assert.That(state == before || state == after, Is.True, $"interrupted before change {k} ({stoppedAt}): {state}\nbefore: {before}\nafter:  {after}");
                // Every record of the state it is in: nothing earlier is lost (an undo forgets only its own offspring).
                Assert.That(reopened.Records.Select(r => r.Id), Is.EqualTo(state == before ? earlier : later), "the records of that state");
                foreach (var member in reopened.Members)
                    Assert.That(member.Document!.ToBytes(), Is.EqualTo(File.ReadAllBytes(reopened.FileOf(member.Id))));
                var files = Directory.GetFiles(Path.Combine(folder, "population")).Select(Path.GetFileName).OrderBy(n => n, StringComparer.Ordinal);
                Assert.That(files, Is.EqualTo(reopened.Members.Select(m => SessionStore.FileName(m.Id)).OrderBy(n => n, StringComparer.Ordinal)), "exactly the members' files");
                // And it goes on working.
                reopened.Breed();
                Assert.That(reopened.Members.Count, Is.EqualTo(6));
            }
        }

        [Test]
        public void ABreedInterruptedAnywhere() => InterruptEverywhere(_ => { }, (session, _) => session.Breed());

        [Test]
        public void AnUndoInterruptedAnywhere() => InterruptEverywhere(session =>
        {
            session.Breed();
            session.Breed();
        }, (session, _) => session.Undo());

        private static EvolutionSettings Baseline => new EvolutionSettings { Mode = SessionMode.Baseline, PopulationSize = 6, RngSeed = 21, Strength = Polimi.ShaderEvo.Core.Operators.MutationStrength.High };

        [Test]
        public void ABaselineGenerationInterruptedAnywhere() => InterruptEverywhere(session =>
        {
            session.Rate(2, Vote.Up);
            session.Rate(5, Vote.Up);
        }, (session, _) => session.Breed(), Baseline);

        [Test]
        public void ABaselineUndoInterruptedAnywhere() => InterruptEverywhere(session =>
        {
            session.Breed(new[] { 3 });
            session.Breed(new[] { session.Members[0].Id, session.Members[1].Id });
        }, (session, _) => session.Undo(), Baseline);

        [Test]
        public void ASaveInterruptedAnywhere() => InterruptEverywhere(_ => { }, (session, assets) => session.SaveElite(3, assets));

        [Test]
        public void AFailureWhileTidyingAfterTheCommitIsNotAFailedAction()
        {
            using var temp = new TempFolder("crash");
            var session = EvolutionSession.Create(temp["session"], Settings, new[] { Corpus.SeedGraph });
            session.Store.BeforeChange = what =>
            {
                if (what.StartsWith("move ", StringComparison.Ordinal)) throw new IOException("the file is locked");
            };
            var outcome = session.Breed();
            session.Store.BeforeChange = null;
            string state = State(session);
            var reopened = EvolutionSession.Open(session.Folder);
            Assert.That(State(reopened), Is.EqualTo(state), "the step happened; opening finishes the tidying");
            Assert.That(outcome.Removed.All(id => File.Exists(Path.Combine(session.Folder, ".history", SessionStore.FileName(id)))), Is.True);
        }

        [Test]
        public void ARatingInterrupted() => InterruptEverywhere(_ => { }, (session, _) => session.Rate(2, Vote.Up));
    }
}
