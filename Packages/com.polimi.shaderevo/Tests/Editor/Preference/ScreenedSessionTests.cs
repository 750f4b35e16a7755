#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preference;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Preference
{
    /// <summary>
    /// Sessions with the pre-screen: the preferences they keep, the gate at work on real steps, and the same votes giving
    /// the same offspring after reopening or undoing.
    /// </summary>
    [TestFixture]
    public sealed class ScreenedSessionTests
    {
        private const string ChosenByModel = "chosen by the preference model";

        private static EvolutionSettings Settings(int? screen) => new EvolutionSettings { PopulationSize = 8, RngSeed = 5, Steady = { Screen = screen } };

        private static EvolutionSession InMemory(int? screen) =>
            EvolutionSession.InMemory("screened", Settings(screen), new[] { (GraphDocument.Load(Corpus.SeedGraph), "seed") }, new PreviewJudge());

        /// <summary>A user who likes bright tiles: a thumbs up to the two brightest members, a thumbs down to the darkest.</summary>
        private static void VoteForBrightness(EvolutionSession session, PreviewJudge eyes)
        {
            var ranked = session.Members.OrderByDescending(m => Brightness(eyes, m)).ThenBy(m => m.Id).ToList();
            session.Rate(ranked[0].Id, Vote.Up);
            session.Rate(ranked[1].Id, Vote.Up);
            session.Rate(ranked[ranked.Count - 1].Id, Vote.Down);
        }

        private static double Brightness(PreviewJudge eyes, Individual member)
        {
            var image = eyes.Preview(member.Document!, GraphFingerprint.Of(member.Document!));
            double sum = 0;
            for (int p = 0; p < image.Width * image.Height; p++) sum += image.Pixels[p * 4] + image.Pixels[p * 4 + 1] + image.Pixels[p * 4 + 2];
            return sum;
        }

        /// <summary>Votes for brightness and breeds until the model is confident (at most ten steps); the step it is confident at is not taken.</summary>
        private static void VoteUntilConfident(EvolutionSession session)
        {
            var eyes = new PreviewJudge();
            for (int step = 0; step < 10; step++)
            {
                VoteForBrightness(session, eyes);
                if (session.Screening.Confidence!.Open) return;
                session.Breed();
            }
            Assert.Fail("the model never predicted a consistent user's votes: " + session.Screening);
        }

        private static List<string> Offspring(EvolutionSession session, StepOutcome outcome) =>
            outcome.Added.Select(id => session.Member(id)).Select(m => string.Join("\n", m.Operations) + "\n" + m.Document!.ToText()).ToList();

        [Test]
        public void ASessionKeepsThePreferencesItsScreensImply()
        {
            var session = InMemory(4);
            var screen0 = session.Members.Select(m => m.Id).ToList();
            session.Rate(screen0[1], Vote.Up);
            session.Rate(screen0[2], Vote.Down);
            session.Breed(new[] { screen0[3], screen0[4] });
            var screen1 = session.Members.Select(m => m.Id).ToList();
            // A parent stays a member, and saving it leaves the step undoable (a saved offspring would not).
            int saved = screen0[3];
            session.SaveElite(saved, "saved");
            var said = session.Preferences.Select(p => $"{p.Screen}: {p.Winner}>{p.Loser} {p.Reason}").ToList();
            var expected = screen0.Where(id => id != screen0[1]).Select(id => $"0: {screen0[1]}>{id} Up")
                .Concat(screen0.Where(id => id != screen0[2]).Select(id => $"0: {id}>{screen0[2]} Down"))
                .Concat(new[] { screen0[3], screen0[4] }.SelectMany(parent => screen0.Where(id => id != screen0[3] && id != screen0[4]).Select(id => $"0: {parent}>{id} Parent")))
                .Concat(screen1.Where(id => id != saved).Select(id => $"1: {saved}>{id} Save"))
                .ToList();
            Assert.That(said, Is.EqualTo(expected));
            session.Undo();
            Assert.That(session.Preferences.Where(p => p.Reason != PreferenceReason.Save).Select(p => $"{p.Screen}: {p.Winner}>{p.Loser} {p.Reason}"),
                Is.EqualTo(expected.Where(e => e.StartsWith("0:", StringComparison.Ordinal) && !e.EndsWith("Parent", StringComparison.Ordinal))),
                "undoing the step takes back its parents' preferences; the votes on the screen before it stay");
        }

        [Test]
        public void MoreLikeThisSaysTheTileBeatsTheRestOfItsScreen()
        {
            var session = InMemory(4);
            var screen0 = session.Members.Select(m => m.Id).ToList();
            session.BreedLike(screen0[2]);
            var said = session.Preferences.Select(p => $"{p.Screen}: {p.Winner}>{p.Loser} {p.Reason}").ToList();
            Assert.That(said, Is.EqualTo(screen0.Where(id => id != screen0[2]).Select(id => $"0: {screen0[2]}>{id} MoreLikeThis")));
        }

        [Test]
        public void WhileTheModelIsUnsureAScreenedSessionBreedsAsAnUnscreenedOne()
        {
            var screened = InMemory(4);
            var plain = InMemory(null);
            for (int step = 0; step < 3; step++)
            {
                // One thumbs up a screen: each screen's preferences alone are too few to fit the held-out model on.
                screened.Rate(screened.Members[step].Id, Vote.Up);
                plain.Rate(plain.Members[step].Id, Vote.Up);
                Assert.That(screened.Screening.Confidence!.Open, Is.False, screened.Screening.ToString());
                Assert.That(Offspring(screened, screened.Breed()), Is.EqualTo(Offspring(plain, plain.Breed())), $"step {step + 1}");
            }
        }

        [Test]
        public void OnceTheModelPredictsTheVotesItChoosesAmongCandidates()
        {
            var session = InMemory(4);
            VoteUntilConfident(session);
            var status = session.Screening;
            Assert.That(status.On && status.Confidence!.Accuracy >= ModelConfidence.MinAccuracy, Is.True, status.ToString());
            var outcome = session.Breed();
            var lines = outcome.Added.Select(id => session.Member(id).Operations.Last()).ToList();
            Assert.That(lines, Has.All.StartWith(ChosenByModel + ": "));
            Assert.That(lines, Has.All.Contain(" of 8 candidates"), "four candidates for each of the two offspring");
            Assert.That(outcome.Added.Select(id => session.Member(id).Fingerprint).Distinct().Count(), Is.EqualTo(2));
        }

        [Test]
        public void ReopeningOrUndoingGivesTheSameScreenedOffspring()
        {
            using var temp = new TempFolder("screened");
            var session = EvolutionSession.Create(temp["session"], Settings(4), new[] { Corpus.SeedGraph });
            VoteUntilConfident(session);
            var preferences = session.Preferences.Select(p => p.ToString()).ToList();
            double? accuracy = session.Screening.Confidence!.Accuracy;
            Copy(temp["session"], temp["before"]);
            var first = Offspring(session, session.Breed());
            Assert.That(first, Has.All.Contain(ChosenByModel), "the step was screened");
            var reopened = EvolutionSession.Open(temp["before"]);
            Assert.That(Offspring(reopened, reopened.Breed()), Is.EqualTo(first), "the same step in the session opened afresh (no preview or feature kept)");

            session.Undo();
            Assert.That(session.Preferences.Select(p => p.ToString()), Is.EqualTo(preferences), "after an undo, the preferences before the step");
            Assert.That(session.Screening.Confidence!.Accuracy, Is.EqualTo(accuracy), "and the same held-out model");
            // The undo does not rewind the random generator, so the step again is another draw; reopened, it is the same one.
            Copy(temp["session"], temp["undone"]);
            var again = Offspring(session, session.Breed());
            Assert.That(again, Has.All.Contain(ChosenByModel));
            var reopenedUndone = EvolutionSession.Open(temp["undone"]);
            Assert.That(Offspring(reopenedUndone, reopenedUndone.Breed()), Is.EqualTo(again), "the step after the undo in the session opened afresh");
        }

        [Test]
        public void TheScreenAndTheScreenOfEachSaveAreKeptInTheSessionFile()
        {
            using var temp = new TempFolder("screened");
            var session = EvolutionSession.Create(temp["session"], Settings(3), new[] { Corpus.SeedGraph });
            session.Breed();
            int id = session.Members[0].Id;
            session.SaveElite(id, temp["Assets"]);
            var reopened = EvolutionSession.Open(temp["session"]);
            Assert.That(reopened.Settings.Steady.Screen, Is.EqualTo(3));
            Assert.That(reopened.Record(id).SavedAt, Is.EqualTo(new[] { 1 }));
            Assert.That(reopened.Preferences.Select(p => p.ToString()), Is.EqualTo(session.Preferences.Select(p => p.ToString())));
            Assert.That(reopened.Preferences.Count(p => p.Reason == PreferenceReason.Save && p.Winner == id && p.Screen == 1), Is.EqualTo(7), "the save beats the seven others of its screen");
            reopened.ChangeSettings(s => s.Steady.Screen = null);
            Assert.That(File.ReadAllText(Path.Combine(temp["session"], "population.json")), Does.Not.Contain("\"screen\""), "off is no field at all");
            Assert.That(EvolutionSession.Open(temp["session"]).Settings.Steady.Screen, Is.Null);
        }

        [Test]
        public void TheBaselineHasNoScreen()
        {
            // The pre-screen is on by default; a baseline session breeds its generations as the original did, and says so.
            using var temp = new TempFolder("baseline");
            var settings = Settings(SteadyOptions.DefaultScreen);
            settings.Mode = SessionMode.Baseline;
            settings.Strength = BreedingSchemes.DefaultStrength(SessionMode.Baseline);
            var session = EvolutionSession.Create(temp["session"], settings, new[] { Corpus.SeedGraph });
            Assert.That(session.Screening.On, Is.False);
            Assert.That(session.Screening.ToString(), Is.EqualTo("screening off"));
            session.Rate(session.Members[0].Id, Vote.Up);
            var outcome = session.Breed();
            Assert.That(outcome.Added.Select(id => session.Member(id).Operations.Last()), Has.None.StartsWith("chosen by the preference model"));
            Assert.That(File.ReadAllText(Path.Combine(temp["session"], "population.json")), Does.Not.Contain("\"screen\""));
            Assert.That(new EvolutionSettings().ScreenInEffect, Is.EqualTo(SteadyOptions.DefaultScreen), "the steady mode screens unless told");
        }

        private static void Copy(string from, string to)
        {
            foreach (var file in Directory.GetFiles(from, "*", SearchOption.AllDirectories))
            {
                string target = Path.Combine(to, Path.GetRelativePath(from, file));
                Directory.CreateDirectory(Path.GetDirectoryName(target)!);
                File.Copy(file, target);
            }
        }
    }
}
