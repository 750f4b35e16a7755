#nullable enable
using System;
using System.Linq;
using UnityEditor;

namespace Polimi.ShaderEvo.Editor.Window
{
    /// <summary>"Evolve from this shader" in the Project window's context menu of shader graphs.</summary>
    internal static class EvolveFromShaderMenu
    {
        private const string Item = "Assets/Evolve from this shader";

        /// <summary>Starts a run in the Shader Evolution window from the selected shader graphs.</summary>
        [MenuItem(Item, false, 2000)]
        private static void Evolve() => ShaderEvolutionWindow.EvolveFrom(SelectedGraphs());

        /// <summary>The item is enabled when the selection holds a shader graph.</summary>
        [MenuItem(Item, true)]
        private static bool CanEvolve() => SelectedGraphs().Length > 0;

        private static string[] SelectedGraphs() => Selection.assetGUIDs
            .Select(guid => AssetDatabase.GUIDToAssetPath(guid))
            .Where(path => path.EndsWith(".shadergraph", StringComparison.OrdinalIgnoreCase))
            .ToArray();
    }
}
