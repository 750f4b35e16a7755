#nullable enable
using System.Collections.Generic;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Window
{
    /// <summary>
    /// One line for a tile's tooltip and the status line out of the errors Unity reports for a shader
    /// (its compiler messages and its importer's log), the same error reported twice counted once.
    /// </summary>
    public static class ShaderErrorText
    {
        /// <summary>
        /// The errors of <paramref name="assetPath"/>'s shader: null when there are none, else how many
        /// and the first few with their file and line.
        /// </summary>
        public static string? Describe(string assetPath, IEnumerable<(string Message, string? File, int Line)> errors)
        {
            var distinct = errors.Where(e => !string.IsNullOrWhiteSpace(e.Message))
                .Select(e => (Message: e.Message.Trim(), e.File, e.Line)).Distinct().ToList();
            if (distinct.Count == 0) return null;
            var shown = distinct.Take(3).Select(e => string.IsNullOrEmpty(e.File) ? e.Message : e.Line > 0 ? $"{e.File}:{e.Line}: {e.Message}" : $"{e.File}: {e.Message}");
            string count = distinct.Count == 1 ? "1 error" : $"{distinct.Count} errors";
            string more = distinct.Count > 3 ? $" (and {distinct.Count - 3} more)" : "";
            return $"{assetPath}: {count}: {string.Join("; ", shown)}{more}";
        }
    }
}
