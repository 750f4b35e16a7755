#nullable enable
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Window;
using UnityEditor;

namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>
    /// Keeps Unity's asset database in step with a session's files: members' graphs are imported in
    /// batches as their previews come up (Shader Graph imports on the main thread, so a whole
    /// population at once would freeze the editor), and files the session moved into its hidden
    /// history (with their .meta files, so an undo brings an asset back with its GUID) leave the database.
    /// </summary>
    internal sealed class SessionAssets
    {
        private readonly string projectRoot;
        private readonly HashSet<int> imported = new HashSet<int>();

        /// <summary>The assets of sessions in the project at <paramref name="projectRoot"/>.</summary>
        public SessionAssets(string projectRoot) => this.projectRoot = projectRoot;

        /// <summary>The asset path of member <paramref name="id"/>'s graph, or null when the session is outside Assets.</summary>
        public string? AssetPath(EvolutionSession session, int id) => AssetPaths.FromFull(projectRoot, session.FileOf(id));

        /// <summary>Imports the graphs of <paramref name="ids"/> that Unity has not seen in one batch.</summary>
        public void Import(EvolutionSession session, IEnumerable<int> ids)
        {
            var paths = ids.Where(id => !imported.Contains(id)).Select(id => (Id: id, Path: AssetPath(session, id))).Where(p => p.Path != null).ToList();
            if (paths.Count == 0) return;
            // StopAssetEditing imports the whole batch at once.
            AssetDatabase.StartAssetEditing();
            try
            {
                foreach (var (id, path) in paths)
                {
                    AssetDatabase.ImportAsset(path!);
                    imported.Add(id);
                }
            }
            finally
            {
                AssetDatabase.StopAssetEditing();
            }
        }

        /// <summary>Forgets the members no longer in the session, and lets Unity drop their files when there were any.</summary>
        public void Forget(EvolutionSession session)
        {
            var members = new HashSet<int>(session.Members.Select(m => m.Id));
            if (imported.RemoveWhere(id => !members.Contains(id)) > 0) AssetDatabase.Refresh();
        }
    }
}
