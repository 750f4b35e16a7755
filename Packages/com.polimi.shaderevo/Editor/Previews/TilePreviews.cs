#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Window;
using UnityEngine;
using Object = UnityEngine.Object;

namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>
    /// The pictures of the window's tiles: the software renderer's at once, Unity's own once the shader
    /// is imported and compiled. Advanced a little every editor frame (<see cref="Tick"/>), so the
    /// editor stays responsive while shaders compile; what it learns goes to the window's model.
    /// </summary>
    internal sealed class TilePreviews : IDisposable
    {
        private const int InFlight = 4;
        private const double AnimationInterval = 1 / 15.0;
        private readonly Dictionary<int, Texture2D> instant = new Dictionary<int, Texture2D>();
        private readonly Dictionary<int, Texture2D> gpu = new Dictionary<int, Texture2D>();
        private readonly Dictionary<int, ShaderCompilation> compilations = new Dictionary<int, ShaderCompilation>();
        private readonly GpuPreviewStage stage = new GpuPreviewStage();
        private readonly PreviewMeshes meshes = new PreviewMeshes();
        private readonly SessionAssets assets;
        private double lastAnimation;

        /// <summary>Previews of sessions in the project at <paramref name="projectRoot"/>, with its textures and sub-graphs.</summary>
        public TilePreviews(string projectRoot, PreviewResources resources)
        {
            assets = new SessionAssets(projectRoot);
            Resources = resources;
        }

        /// <summary>The textures and sub-graphs the instant previews use.</summary>
        public PreviewResources Resources { get; }

        /// <summary>The preview mesh: a built-in name or a mesh asset's path.</summary>
        public string Mesh { get; private set; } = "sphere";

        /// <summary>The preview scene.</summary>
        public PreviewScene Scene { get; private set; } = PreviewScene.Default;

        /// <summary>Tile size in pixels.</summary>
        public int Size { get; set; } = 128;

        /// <summary>Why the mesh cannot be shown as chosen (for the status line), or null.</summary>
        public string? MeshProblem { get; private set; }

        /// <summary>Shows <paramref name="mesh"/> in <paramref name="scene"/> from now on: every picture is made again.</summary>
        public void View(string mesh, PreviewScene scene)
        {
            if (mesh == Mesh && scene == Scene) return;
            Mesh = mesh;
            Scene = scene;
            MeshProblem = meshes.Get(mesh).Problem;
            Drop(instant);
            Drop(gpu);
        }

        /// <summary>The picture of member <paramref name="id"/>: Unity's when its tile is ready, else the instant one (made now if need be).</summary>
        public Texture Picture(WindowModel model, int id)
        {
            if (model.Tile(id).State == TileState.Ready && gpu.TryGetValue(id, out var rendered)) return rendered;
            if (instant.TryGetValue(id, out var known)) return known;
            var (_, coreMesh, _) = meshes.Get(Mesh);
            var image = new PreviewRenderer(model.Session.Member(id).Document!, Resources).Render(new PreviewSettings { Mesh = coreMesh, Scene = Scene, Size = Size });
            var texture = new Texture2D(image.Width, image.Height, TextureFormat.RGBA32, false) { hideFlags = HideFlags.HideAndDontSave };
            texture.LoadRawTextureData(image.ToSrgbBytes(bottomRowFirst: true));
            texture.Apply();
            instant[id] = texture;
            return texture;
        }

        /// <summary>
        /// One frame's work: imports new members, advances a few compilations, draws the newly compiled
        /// and (in the dark room, whose light circles) the animated tiles. Returns whether a tile changed.
        /// </summary>
        public bool Tick(WindowModel model, double time)
        {
            bool changed = Forget(model);
            assets.Sync(model.Session);
            int inFlight = compilations.Keys.Count(id => model.Tile(id).State == TileState.Compiling);
            while (inFlight < InFlight && model.NextPreview() is int next)
            {
                string? path = assets.AssetPath(model.Session, next);
                if (path == null)
                {
                    // Not a shader error: the window opens only sessions under Assets, so this is a moved folder.
                    model.CancelPreviews();
                    changed = true;
                    break;
                }
                compilations[next] = new ShaderCompilation(path);
                model.Compiling(next);
                inFlight++;
            }
            foreach (var id in compilations.Keys.ToList())
            {
                var tile = model.Tile(id).State;
                if (tile == TileState.Ready)
                {
                    // Kept for its material: drawn again after a change of mesh or scene.
                    if (!gpu.ContainsKey(id))
                    {
                        Draw(id, compilations[id], (float)time);
                        changed = true;
                    }
                    continue;
                }
                if (tile != TileState.Compiling)
                {
                    Stop(id); // cancelled
                    continue;
                }
                var (state, errors) = compilations[id].Poll();
                if (state == TileState.Compiling) continue;
                changed = true;
                if (state == TileState.Ready)
                {
                    Draw(id, compilations[id], (float)time);
                    model.Ready(id);
                    continue;
                }
                Stop(id);
                // The replacement is a new member: the next frame imports it and queues its preview.
                model.Failed(id, errors ?? "the shader has errors");
            }
            if (Scene.PointLight && time - lastAnimation >= AnimationInterval)
            {
                lastAnimation = time;
                foreach (var member in model.PageMembers)
                    if (model.Tile(member.Id).State == TileState.Ready && compilations.TryGetValue(member.Id, out var ready)) Draw(member.Id, ready, (float)time);
                changed = true;
            }
            return changed;
        }

        /// <summary>Releases every texture, material and the preview scene.</summary>
        public void Dispose()
        {
            Drop(instant);
            Drop(gpu);
            foreach (var compilation in compilations.Values) compilation.Dispose();
            compilations.Clear();
            stage.Dispose();
        }

        private void Draw(int id, ShaderCompilation compilation, float time)
        {
            var (unityMesh, coreMesh, _) = meshes.Get(Mesh);
            var (eye, radius) = PreviewFraming.For(coreMesh);
            var picture = stage.Render(compilation.Material!, unityMesh!, radius, eye, Scene, time, Size);
            if (gpu.TryGetValue(id, out var old)) Object.DestroyImmediate(old);
            gpu[id] = picture;
        }

        /// <summary>Drops the pictures and compilations of members no longer in the session.</summary>
        private bool Forget(WindowModel model)
        {
            var members = new HashSet<int>(model.Session.Members.Select(m => m.Id));
            var gone = instant.Keys.Concat(gpu.Keys).Concat(compilations.Keys).Where(id => !members.Contains(id)).Distinct().ToList();
            foreach (var id in gone)
            {
                Stop(id);
                if (instant.TryGetValue(id, out var picture)) Object.DestroyImmediate(picture);
                instant.Remove(id);
                if (gpu.TryGetValue(id, out var rendered)) Object.DestroyImmediate(rendered);
                gpu.Remove(id);
            }
            return gone.Count > 0;
        }

        private void Stop(int id)
        {
            if (!compilations.TryGetValue(id, out var compilation)) return;
            compilation.Dispose();
            compilations.Remove(id);
        }

        private static void Drop(Dictionary<int, Texture2D> pictures)
        {
            foreach (var picture in pictures.Values) Object.DestroyImmediate(picture);
            pictures.Clear();
        }
    }
}
