using System;
using System.IO;
using NUnit.Framework;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary><c>simulate-compare</c>: the ablation table from suite runs, and its errors on files that are not runs.tsv tables.</summary>
    [TestFixture]
    public sealed class SimulateCompareCommandTests
    {
        private const string Header = "noise\ttarget\tkind\tproject\tmode\trng\treached\tactions\tsteps\ttiles\tuserSeconds\tbest\tbestRelative\tseconds\tstop";
        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-compare-cli-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        private string Write(string name, params string[] rows)
        {
            string path = Path.Combine(folder, name);
            File.WriteAllText(path, Header + "\n" + string.Join("\n", rows) + "\n");
            return path;
        }

        private static string Row(int target, string project, string mode, int reached, int steps, double seconds, string noise = "0.03") =>
            $"{noise}\t{target}\tedited\t{project}\t{mode}\t1\t{reached}\t10\t{steps}\t20\t{seconds.ToString(System.Globalization.CultureInfo.InvariantCulture)}\t0.1\t0.4\t1.0\treached";

        private string Base() => Write("base.tsv",
            Row(1, "a", "steady", 1, 0, 20), Row(1, "a", "baseline", 1, 3, 100),
            Row(2, "a", "steady", 0, 9, 310), Row(2, "a", "baseline", 0, 9, 320),
            Row(3, "b", "steady", 1, 4, 150), Row(3, "b", "baseline", 0, 9, 330),
            Row(4, "b", "steady", 1, 5, 400), Row(4, "b", "baseline", 0, 9, 340),
            Row(1, "a", "steady", 0, 9, 300, noise: "0"), Row(1, "a", "baseline", 0, 9, 300, noise: "0"));

        [Test]
        public void EachRunIsPairedWithTheDefaultsAndTheBaseline()
        {
            string candidate = Write("better.tsv", Row(1, "a", "steady", 1, 0, 20), Row(2, "a", "steady", 1, 3, 100), Row(3, "b", "steady", 1, 2, 60), Row(4, "b", "steady", 1, 6, 250));
            var table = CliRunner.Ok("simulate-compare", Base(), "better=" + candidate).Out;
            // Defaults: 20 and 150 within 300 (400 is over the budget, so a failure at 300); the baseline's 100, 300, 300, 300.
            Assert.That(table, Does.Contain("| defaults | 1/4 (25%) | 2/4 (50%) | 1 | 225.0 | 192.5 | – |"));
            Assert.That(table, Does.Contain("| better | 3/4 (75%) | 4/4 (100%) | 1 | 80.0 | 107.5 | 2 / 0, p = 0.500 |"));
            Assert.That(table, Does.Contain("| 3.75 ("), "the baseline's median 300 over 80");
            Assert.That(table, Does.Contain("| 2.33 ("), "the baseline's mean 250 over 107.5");
            Assert.That(CliRunner.Ok("simulate-compare", Base(), "K = 8=" + candidate).Out, Does.Contain("| K = 8 | 3/4 (75%) |"), "a name may hold an =");
            Assert.That(CliRunner.Ok("simulate-compare", Base(), "--noise", "0").Out, Does.Contain("| defaults | 0/1 (0%) | 0/1 (0%) | 0 | 300.0 | 300.0 | – |"));
        }

        [Test]
        public void WhatIsNotARunsTableIsALocatedError()
        {
            string base_ = Base();
            Assert.That(CliRunner.Fails("simulate-compare", Path.Combine(folder, "none.tsv")), Does.Contain("none.tsv: cannot read it"));
            File.WriteAllText(Path.Combine(folder, "empty.tsv"), "");
            Assert.That(CliRunner.Fails("simulate-compare", Path.Combine(folder, "empty.tsv")), Does.Contain("empty.tsv: line 1: expected the header of a simulate-suite runs.tsv, found an empty file"));
            File.WriteAllText(Path.Combine(folder, "header.tsv"), "noise\ttarget\tproject\n");
            Assert.That(CliRunner.Fails("simulate-compare", Path.Combine(folder, "header.tsv")), Does.Contain("header.tsv: line 1: expected the header of a simulate-suite runs.tsv, missing the columns mode, rng, reached, steps, userSeconds"));
            string bad = Write("bad.tsv", Row(1, "a", "steady", 1, 0, 20), Row(2, "a", "steady", 1, 0, 20).Replace("\t1\t10\t", "\tyes\t10\t"));
            Assert.That(CliRunner.Fails("simulate-compare", base_, "x=" + bad), Does.Contain("bad.tsv: line 3, column reached: expected 1 or 0, found \"yes\""));
            string shortRow = Write("short.tsv", "0.03\t1\tedited\ta\tsteady");
            Assert.That(CliRunner.Fails("simulate-compare", base_, "x=" + shortRow), Does.Contain("short.tsv: line 2: expected 15 tab-separated columns, found 5 (no reached)"));
            string twice = Write("twice.tsv", Row(1, "a", "steady", 1, 0, 20), Row(1, "a", "steady", 1, 0, 30));
            Assert.That(CliRunner.Fails("simulate-compare", base_, "x=" + twice), Does.Contain("twice.tsv: line 3: a second session of target 1, rng 1, steady mode at noise 0.03"));
            string other = Write("other.tsv", Row(9, "a", "steady", 1, 0, 20));
            Assert.That(CliRunner.Fails("simulate-compare", base_, "x=" + other), Does.Contain("other.tsv: target 9, rng 1 has no steady and baseline session in"));
            Assert.That(CliRunner.Fails("simulate-compare", base_, "nameless"), Does.Contain("nameless: expected NAME=RUNS"));
            Assert.That(CliRunner.Fails("simulate-compare", other), Does.Contain("expected steady and baseline sessions at noise 0.03, found 1 and 0"));
        }
    }
}
