#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Window;
using UnityEditor;
using UnityEditor.AssetImporters;
using UnityEditor.Rendering;
using UnityEngine;
using Object = UnityEngine.Object;

namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>
    /// One individual's shader on its way to a GPU preview: the imported shader, a material of it, and
    /// its passes compiled in the background (Unity's asynchronous compilation would draw a cyan
    /// placeholder for a pass not compiled yet, so the tile waits for every pass). Errors come from the
    /// shader compiler and from the importer's log: Shader Graph imports a graph it cannot generate as
    /// its magenta error shader, which compiles cleanly, and reports why only in the log.
    /// </summary>
    internal sealed class ShaderCompilation : IDisposable
    {
        private readonly string assetPath;
        private Shader? shader;

        /// <summary>The compilation of the shader imported from <paramref name="assetPath"/>.</summary>
        public ShaderCompilation(string assetPath) => this.assetPath = assetPath;

        /// <summary>The material to draw, once <see cref="Poll"/> said ready.</summary>
        public Material? Material { get; private set; }

        /// <summary>Advances the compilation: compiling, ready, or error with Unity's messages.</summary>
        public (TileState State, string? Errors) Poll()
        {
            if (shader == null)
            {
                shader = AssetDatabase.LoadAssetAtPath<Shader>(assetPath);
                if (shader == null) return (TileState.Error, Errors() ?? $"{assetPath}: Unity did not import it as a shader");
            }
            if (Errors() is string early) return (TileState.Error, early);
            if (Material == null) Material = new Material(shader) { hideFlags = HideFlags.HideAndDontSave };
            bool waiting = false;
            for (int pass = 0; pass < Material.passCount; pass++)
            {
                if (ShaderUtil.IsPassCompiled(Material, pass)) continue;
                ShaderUtil.CompilePass(Material, pass, false);
                waiting = true;
            }
            if (waiting || ShaderUtil.anythingCompiling) return (TileState.Compiling, null);
            // Compiler errors of the passes appear once they are compiled.
            return Errors() is string late ? (TileState.Error, late) : (TileState.Ready, null);
        }

        /// <summary>Destroys the material.</summary>
        public void Dispose()
        {
            if (Material != null) Object.DestroyImmediate(Material);
            Material = null;
        }

        private string? Errors()
        {
            var errors = new List<(string Message, string? File, int Line)>();
            if (shader != null && ShaderUtil.ShaderHasError(shader))
                errors.AddRange(ShaderUtil.GetShaderMessages(shader)
                    .Where(m => m.severity == ShaderCompilerMessageSeverity.Error)
                    .Select(m => (m.message, (string?)m.file, m.line)));
            var log = AssetImporter.GetImportLog(assetPath);
            if (log != null)
                errors.AddRange(log.logEntries
                    .Where(e => (e.flags & ImportLogFlags.Error) != 0)
                    .Select(e => (e.message, (string?)e.file, e.line)));
            return ShaderErrorText.Describe(assetPath, errors);
        }
    }
}
