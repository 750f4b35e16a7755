#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Preference;

namespace Polimi.ShaderEvo.Core.Tests.Preference
{
    /// <summary>Each preference a screen implies, on screens made by hand: who beats whom, and what implies nothing.</summary>
    [TestFixture]
    public sealed class ImpliedPreferencesTests
    {
        private static string[] Pairs(ScreenRecord screen) => ImpliedPreferences.Of(screen).Select(p => $"{p.Winner}>{p.Loser} {p.Reason}").ToArray();

        [Test]
        public void ANewThumbsUpBeatsEveryTileNotVotedUp()
        {
            // #1 new up; #2 came with an up (no new one); #3, #4 no votes; #5 a new down only.
            var screen = new ScreenRecord(3, new[]
            {
                new ScreenTile(1, 1, 0), new ScreenTile(2, 1, 0, upsBefore: 1), new ScreenTile(3, 0, 0), new ScreenTile(4, 0, 0), new ScreenTile(5, 0, 1),
            });
            var ups = ImpliedPreferences.Of(screen).Where(p => p.Reason == PreferenceReason.Up).ToList();
            Assert.That(ups.Select(p => $"{p.Winner}>{p.Loser}"), Is.EqualTo(new[] { "1>3", "1>4", "1>5" }), "not over #2, voted up before, and an old up implies nothing new");
            Assert.That(ups.All(p => p.Screen == 3), Is.True);
        }

        [Test]
        public void EveryTileNotVotedDownBeatsANewThumbsDown()
        {
            // #4 new down; #3 came with a down; #1 has an up (not voted down, so it beats #4 too).
            var screen = new ScreenRecord(0, new[] { new ScreenTile(1, 1, 0, upsBefore: 1), new ScreenTile(2, 0, 0), new ScreenTile(3, 0, 1, downsBefore: 1), new ScreenTile(4, 0, 1) });
            Assert.That(Pairs(screen), Is.EqualTo(new[] { "1>4 Down", "2>4 Down" }));
        }

        [Test]
        public void AChosenParentBeatsTheRestOfItsScreenButNotTheOtherParent()
        {
            var screen = new ScreenRecord(1, new[] { new ScreenTile(1, 0, 0), new ScreenTile(2, 0, 0), new ScreenTile(3, 0, 0), new ScreenTile(4, 0, 0) },
                new[] { (2, PreferenceReason.Parent), (4, PreferenceReason.Parent) });
            Assert.That(Pairs(screen), Is.EqualTo(new[] { "2>1 Parent", "2>3 Parent", "4>1 Parent", "4>3 Parent" }));
        }

        [Test]
        public void ASaveBeatsTheRestOfItsScreen()
        {
            var screen = new ScreenRecord(2, new[] { new ScreenTile(7, 0, 0), new ScreenTile(8, 0, 0), new ScreenTile(9, 0, 0) }, new[] { (8, PreferenceReason.Save) });
            Assert.That(Pairs(screen), Is.EqualTo(new[] { "8>7 Save", "8>9 Save" }));
        }

        [Test]
        public void MoreLikeThisBeatsTheRestOfItsScreen()
        {
            var screen = new ScreenRecord(2, new[] { new ScreenTile(7, 0, 0), new ScreenTile(8, 0, 0) }, new[] { (7, PreferenceReason.MoreLikeThis) });
            Assert.That(Pairs(screen), Is.EqualTo(new[] { "7>8 MoreLikeThis" }));
        }

        [Test]
        public void APickOfATileNotOnTheScreenOrTwiceSaysNothingMore()
        {
            var screen = new ScreenRecord(2, new[] { new ScreenTile(7, 0, 0), new ScreenTile(8, 0, 0) },
                new[] { (5, PreferenceReason.Save), (7, PreferenceReason.Save), (7, PreferenceReason.Save) });
            Assert.That(Pairs(screen), Is.EqualTo(new[] { "7>8 Save" }));
        }

        [Test]
        public void AScreenWithoutNewVotesOrPicksImpliesNothing()
        {
            var screen = new ScreenRecord(4, new[] { new ScreenTile(1, 2, 0, 2, 0), new ScreenTile(2, 0, 1, 0, 1), new ScreenTile(3, 0, 0) });
            Assert.That(ImpliedPreferences.Of(screen), Is.Empty);
        }
    }
}
