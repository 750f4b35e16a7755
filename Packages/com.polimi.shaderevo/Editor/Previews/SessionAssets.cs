#nullable enable
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Window;
using UnityEditor;

namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>
    /// Keeps Unity's asset database in step with a session's files: new members' graphs are imported in
    /// one batch, and files the session moved into its hidden history (with their .meta files, so
    /// an undo brings an asset back with its GUID) leave the database.
    /// </summary>
    internal sealed class SessionAssets
    {
        private readonly string projectRoot;
        private readonly Dictionary<int, string> imported = new Dictionary<int, string>();

        /// <summary>The assets of sessions in the project at <paramref name="projectRoot"/>.</summary>
        public SessionAssets(string projectRoot) => this.projectRoot = projectRoot;

        /// <summary>The asset path of member <paramref name="id"/>'s graph, or null when the session is outside Assets.</summary>
        public string? AssetPath(EvolutionSession session, int id) => AssetPaths.FromFull(projectRoot, session.FileOf(id));

        /// <summary>Imports the graphs of members Unity has not seen, and forgets those gone; returns the ids imported.</summary>
        public IReadOnlyList<int> Sync(EvolutionSession session)
        {
            var members = session.Members.Select(m => m.Id).ToList();
            var added = members.Where(id => !imported.ContainsKey(id)).ToList();
            bool removed = imported.Keys.Any(id => !members.Contains(id));
            foreach (var id in imported.Keys.Where(id => !members.Contains(id)).ToList()) imported.Remove(id);
            if (added.Count > 0)
            {
                // One import for the whole step: StopAssetEditing imports every file in one batch.
                AssetDatabase.StartAssetEditing();
                try
                {
                    foreach (var id in added)
                        if (AssetPath(session, id) is string path)
                        {
                            AssetDatabase.ImportAsset(path, ImportAssetOptions.ForceSynchronousImport);
                            imported[id] = path;
                        }
                }
                finally
                {
                    AssetDatabase.StopAssetEditing();
                }
            }
            if (removed) AssetDatabase.Refresh();
            return added;
        }
    }
}
