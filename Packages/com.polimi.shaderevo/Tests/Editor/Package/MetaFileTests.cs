#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace Polimi.ShaderEvo.Core.Tests.Package
{
    /// <summary>
    /// A git-installed package is read-only, and Unity silently ignores any file or folder without a
    /// committed .meta: every entry needs one, with a GUID no other entry shares.
    /// </summary>
    [TestFixture]
    public sealed class MetaFileTests
    {
        private static readonly Regex GuidLine = new Regex("^guid: ([0-9a-f]{32})\\s*$", RegexOptions.Multiline);

        private static string PackageRoot() => Support.Corpus.PackageRoot();

        private static bool Skipped(string name) => name.StartsWith(".", StringComparison.Ordinal) || name.EndsWith("~", StringComparison.Ordinal);

        private static IEnumerable<string> Entries(string folder)
        {
            foreach (var entry in Directory.EnumerateFileSystemEntries(folder).OrderBy(e => e, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(entry);
                if (Skipped(name) || name.EndsWith(".meta", StringComparison.Ordinal)) continue;
                yield return entry;
                if (Directory.Exists(entry))
                    foreach (var inner in Entries(entry)) yield return inner;
            }
        }

        [Test]
        public void EveryFileAndFolderHasAMetaWithAUniqueGuid()
        {
            string root = PackageRoot();
            var missing = new List<string>();
            var guids = new Dictionary<string, string>(StringComparer.Ordinal);
            var duplicates = new List<string>();
            foreach (var entry in Entries(root))
            {
                string relative = entry.Substring(root.Length + 1);
                string meta = entry + ".meta";
                if (!File.Exists(meta))
                {
                    missing.Add(relative);
                    continue;
                }
                string text = File.ReadAllText(meta);
                var match = GuidLine.Match(text);
                Assert.That(text, Does.StartWith("fileFormatVersion: 2\n"), $"{relative}.meta");
                Assert.That(match.Success, Is.True, $"{relative}.meta has no 32-hex guid line");
                if (Directory.Exists(entry)) Assert.That(text, Does.Contain("folderAsset: yes"), $"{relative}.meta is a folder's");
                string guid = match.Groups[1].Value;
                if (guids.TryGetValue(guid, out var other)) duplicates.Add($"{relative} and {other}");
                else guids[guid] = relative;
            }
            Assert.That(missing, Is.Empty, "entries without a .meta (run tools/metas.py)");
            Assert.That(duplicates, Is.Empty, "entries sharing a GUID");
            Assert.That(guids.Count, Is.GreaterThan(10));
        }

        [Test]
        public void NoMetaWithoutItsAsset()
        {
            string root = PackageRoot();
            var orphans = Directory.EnumerateFiles(root, "*.meta", SearchOption.AllDirectories)
                .Where(m => !m.Substring(root.Length).Split(Path.DirectorySeparatorChar).Any(part => part.EndsWith("~", StringComparison.Ordinal)))
                .Where(m => !File.Exists(m.Substring(0, m.Length - 5)) && !Directory.Exists(m.Substring(0, m.Length - 5)))
                .ToList();
            Assert.That(orphans, Is.Empty);
        }
    }
}
