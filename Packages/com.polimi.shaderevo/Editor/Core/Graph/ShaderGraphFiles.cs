#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>Finds Shader Graph files (<c>.shadergraph</c>, <c>.shadersubgraph</c>, in any letter case) under files and folders.</summary>
    public static class ShaderGraphFiles
    {
        /// <summary>Whether <paramref name="path"/> has a Shader Graph extension.</summary>
        public static bool HasShaderGraphExtension(string path) =>
            path.EndsWith(".shadergraph", StringComparison.OrdinalIgnoreCase) || path.EndsWith(".shadersubgraph", StringComparison.OrdinalIgnoreCase);

        /// <summary>
        /// The files named and the Shader Graph files under the folders named (recursively, sorted);
        /// paths that do not exist go to <paramref name="missing"/>.
        /// </summary>
        public static IReadOnlyList<string> Find(IEnumerable<string> paths, List<string> missing)
        {
            var result = new List<string>();
            foreach (var path in paths)
            {
                if (File.Exists(path)) result.Add(path);
                else if (Directory.Exists(path))
                    result.AddRange(Directory.EnumerateFiles(path, "*", SearchOption.AllDirectories)
                        .Where(HasShaderGraphExtension)
                        .OrderBy(f => f, StringComparer.Ordinal));
                else missing.Add(path);
            }
            return result;
        }
    }
}
