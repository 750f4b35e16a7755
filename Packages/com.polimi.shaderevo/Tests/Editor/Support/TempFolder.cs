#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Tests.Support
{
    /// <summary>A fresh folder under the system's temp folder, deleted on dispose; and folder snapshots.</summary>
    internal sealed class TempFolder : IDisposable
    {
        public TempFolder(string label)
        {
            Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), $"shaderevo-{label}-{Guid.NewGuid():N}");
            Directory.CreateDirectory(Path);
        }

        public string Path { get; }

        /// <summary>A path inside the folder.</summary>
        public string this[string relative] => System.IO.Path.Combine(Path, relative);

        public void Dispose()
        {
            if (Directory.Exists(Path)) Directory.Delete(Path, true);
        }

        /// <summary>Every file under <paramref name="folder"/> by relative path (forward slashes), with its bytes.</summary>
        public static SortedDictionary<string, byte[]> Snapshot(string folder)
        {
            var files = new SortedDictionary<string, byte[]>(StringComparer.Ordinal);
            foreach (var file in Directory.GetFiles(folder, "*", SearchOption.AllDirectories))
                files[System.IO.Path.GetRelativePath(folder, file).Replace('\\', '/')] = File.ReadAllBytes(file);
            return files;
        }

        /// <summary>The first difference between two snapshots, or null when they are identical.</summary>
        public static string? Difference(SortedDictionary<string, byte[]> a, SortedDictionary<string, byte[]> b)
        {
            foreach (var name in a.Keys.Union(b.Keys).OrderBy(n => n, StringComparer.Ordinal))
            {
                if (!a.ContainsKey(name)) return "only in the second: " + name;
                if (!b.ContainsKey(name)) return "only in the first: " + name;
                int at = Bytes.FirstDifference(a[name], b[name]);
                if (at >= 0) return $"{name} differs at byte {at}";
            }
            return null;
        }
    }
}
