using System;
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace Polimi.ShaderEvo.Editor.Tests
{
    /// <summary>
    /// The stubs hold exactly the Unity members that <c>UnityApi.tsv</c> lists, each with the place in
    /// Unity 2022.3's reference source (UnityCsReference, branch 2022.3) where it was compared, and
    /// whether Unity 6000.0 has it too.
    /// </summary>
    public class UnityApiTests
    {
        private static string[][] Rows() => File.ReadAllLines(Path.Combine(TestContext.CurrentContext.TestDirectory, "UnityApi.tsv"))
            .Skip(1).Where(line => line.Length > 0).Select(line => line.Split('\t')).ToArray();

        [Test]
        public void EveryStubbedMemberIsListedWithItsSource()
        {
            var listed = Rows().Select(row => row[0]).ToList();
            var stubbed = UnityApiSignature.Of(typeof(UnityEngine.Object).Assembly).ToList();
            Assert.That(stubbed.Except(listed), Is.Empty, "stubbed but not listed in UnityApi.tsv");
            Assert.That(listed.Except(stubbed), Is.Empty, "listed in UnityApi.tsv but not stubbed (or stubbed differently)");
            Assert.That(listed, Is.Unique);
        }

        [Test]
        public void EveryRowNamesTheReferenceSourceAndUnity6()
        {
            foreach (var row in Rows())
            {
                Assert.That(row.Length, Is.EqualTo(3), row[0]);
                Assert.That(row[1], Does.Match(@"^(Runtime|Editor|Modules|ModuleOverrides)/[^\t]+\.cs:\d+$"), $"{row[0]}: the 2022.3 source file and line");
                Assert.That(row[2], Does.Match(@"^yes( \(.+\))?$"), $"{row[0]}: Unity 6000.0 must have it too (a difference that keeps the package compiling is noted in brackets)");
            }
        }
    }
}
