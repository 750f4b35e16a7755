#nullable enable
using System;
using System.IO;

namespace Polimi.ShaderEvo.Core.Window
{
    /// <summary>
    /// Unity's asset paths (<c>Assets/Folder/File.shadergraph</c>: relative to the project's root, with
    /// forward slashes) as the window's folder and seed fields hold them.
    /// </summary>
    public static class AssetPaths
    {
        /// <summary><paramref name="path"/> with forward slashes and no trailing slash.</summary>
        public static string Normalized(string path) => path.Trim().Replace('\\', '/').TrimEnd('/');

        /// <summary>
        /// Why <paramref name="path"/> cannot be a folder of this project's assets (named <paramref name="what"/>
        /// in the message), or null when it can: it must be <c>Assets</c> or below it, without <c>..</c>.
        /// </summary>
        public static string? FolderProblem(string path, string what)
        {
            string normalized = Normalized(path);
            if (normalized.Length == 0) return $"{what}: choose a folder under Assets";
            if (normalized != "Assets" && !normalized.StartsWith("Assets/", StringComparison.Ordinal))
                return $"{what} \"{path}\": expected a folder under Assets (Unity imports only what is there)";
            foreach (var part in normalized.Split('/'))
                if (part.Length == 0 || part == "." || part == "..")
                    return $"{what} \"{path}\": expected a plain path under Assets, without empty, \".\" or \"..\" parts";
            return null;
        }

        /// <summary>The file system path of asset path <paramref name="assetPath"/> in the project at <paramref name="projectRoot"/>.</summary>
        public static string Full(string projectRoot, string assetPath) =>
            Path.Combine(projectRoot, Normalized(assetPath).Replace('/', Path.DirectorySeparatorChar));

        /// <summary>
        /// The asset path of file system path <paramref name="fullPath"/> in the project at
        /// <paramref name="projectRoot"/>, or null when it is not in the project's Assets folder.
        /// </summary>
        public static string? FromFull(string projectRoot, string fullPath)
        {
            string root = Normalized(Path.GetFullPath(projectRoot)) + "/";
            string full = Normalized(Path.GetFullPath(fullPath));
            if (!full.StartsWith(root, StringComparison.Ordinal)) return null;
            string relative = full.Substring(root.Length);
            return relative == "Assets" || relative.StartsWith("Assets/", StringComparison.Ordinal) ? relative : null;
        }

        /// <summary>
        /// The first of <c><paramref name="parent"/>/<paramref name="stem"/> 1</c>, <c>… 2</c>, … that does not
        /// exist yet in the project at <paramref name="projectRoot"/>: the default folder of a new run.
        /// </summary>
        public static string FreeFolder(string projectRoot, string parent, string stem)
        {
            for (int n = 1; ; n++)
            {
                string candidate = $"{Normalized(parent)}/{stem} {n}";
                string full = Full(projectRoot, candidate);
                if (!Directory.Exists(full) && !File.Exists(full)) return candidate;
            }
        }
    }
}
