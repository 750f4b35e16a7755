#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Scene;
using Polimi.ShaderEvo.Core.Preview.Textures;
using Polimi.ShaderEvo.Core.Window;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>
    /// The pictures of the window's tiles: the software renderer's at once, Unity's own once the shader
    /// is imported and compiled. Advanced a little at a time (<see cref="Tick"/>, a few times a second),
    /// so the editor stays responsive while shaders compile; what it learns goes to the window's model.
    /// </summary>
    internal sealed class TilePreviews : IDisposable
    {
        private const int InFlight = 4;
        private const double AnimationInterval = 1 / 8.0;
        private readonly Dictionary<int, Texture2D> instant = new Dictionary<int, Texture2D>();
        // One render texture per tile, drawn into on the GPU at every frame of a moving light.
        private readonly Dictionary<int, RenderTexture> gpu = new Dictionary<int, RenderTexture>();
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

        /// <summary>The preview mesh.</summary>
        public MeshChoice Mesh { get; private set; } = MeshChoice.Sphere;

        /// <summary>The preview scene.</summary>
        public PreviewScene Scene { get; private set; } = PreviewScene.Default;

        /// <summary>Tile size in points (pictures are made at the screen's pixels per point).</summary>
        public int Size { get; set; } = 128;

        /// <summary>Why the mesh cannot be shown as chosen (for the status line), or null.</summary>
        public string? MeshProblem { get; private set; }

        /// <summary>Shows <paramref name="mesh"/> in <paramref name="scene"/> from now on: every picture is made again.</summary>
        public void View(MeshChoice mesh, PreviewScene scene)
        {
            if (mesh == Mesh && scene == Scene) return;
            Mesh = mesh;
            Scene = scene;
            MeshProblem = meshes.Get(mesh).Problem;
            Drop(instant);
            Drop(gpu);
        }

        /// <summary>Whether <see cref="Tick"/> has anything to do: previews to make, shaders compiling, or a light that moves.</summary>
        public bool Busy(WindowModel model) => Compiling(model)
            || model.NextPreview() != null || Scene.LightMoves || model.PageMembers.Any(m => model.Tile(m.Id).State == TileState.Ready && !gpu.ContainsKey(m.Id));

        /// <summary>Whether a shader is being imported or compiled for a tile.</summary>
        public bool Compiling(WindowModel model) => compilations.Keys.Any(id => model.Tile(id).State == TileState.Compiling);

        /// <summary>The picture of member <paramref name="id"/>: Unity's when its tile is ready, else the instant one (made now if need be).</summary>
        public Texture Picture(WindowModel model, int id)
        {
            if (model.Tile(id).State == TileState.Ready && gpu.TryGetValue(id, out var rendered)) return rendered;
            if (instant.TryGetValue(id, out var known)) return known;
            var texture = Instant(model.Session.Member(id).Document!);
            instant[id] = texture;
            return texture;
        }

        /// <summary>The software renderer's picture of <paramref name="document"/> in the mesh and scene shown: a new texture the caller destroys.</summary>
        public Texture2D Instant(GraphDocument document)
        {
            var (_, coreMesh, _) = meshes.Get(Mesh);
            var image = new PreviewRenderer(document, Resources).Render(new PreviewSettings { Mesh = coreMesh, Scene = Scene, Size = Pixels });
            var texture = new Texture2D(image.Width, image.Height, TextureFormat.RGBA32, false) { hideFlags = HideFlags.HideAndDontSave };
            texture.LoadRawTextureData(image.ToSrgbBytes(bottomRowFirst: true));
            texture.Apply();
            return texture;
        }

        /// <summary>
        /// One tick's work: imports the graph whose preview comes next (one per tick, the page shown first), looks at the shaders
        /// compiling, draws the tiles of the page that are ready (again, in a scene whose light moves).
        /// Returns what changed: nothing, only pictures, or tile states (the model's).
        /// </summary>
        public TickChange Tick(WindowModel model, double time)
        {
            var change = TickChange.None;
            foreach (var id in compilations.Keys.Where(id => !model.Session.Members.Any(m => m.Id == id)).ToList()) Stop(id);
            Forget(instant, model);
            Forget(gpu, model);
            assets.Forget(model.Session);

            int inFlight = compilations.Keys.Count(id => model.Tile(id).State == TileState.Compiling);
            // One import a tick: a URP Lit graph's import alone takes a noticeable moment on the main thread.
            if (inFlight < InFlight && model.NextPreview() is int next)
            {
                if (assets.AssetPath(model.Session, next) is not string path)
                {
                    // The window opens only sessions under Assets, so this is a folder moved meanwhile: not a shader error.
                    model.PreviewsUnavailable("the session folder is no longer under Assets");
                    return TickChange.Tiles;
                }
                model.Compiling(next);
                assets.Import(model.Session, next);
                compilations[next] = new ShaderCompilation(path);
                change = TickChange.Tiles;
            }

            var page = new HashSet<int>(model.PageMembers.Select(m => m.Id));
            bool animate = Scene.LightMoves && time - lastAnimation >= AnimationInterval;
            if (animate) lastAnimation = time;
            foreach (var id in compilations.Keys.ToList())
            {
                var state = model.Tile(id).State;
                if (state == TileState.Ready)
                {
                    // Kept for its material: drawn for the page in view, again after a change of mesh or scene.
                    if (page.Contains(id) && (!gpu.ContainsKey(id) || animate) && Draw(id, compilations[id], (float)time))
                        change = Max(change, TickChange.Pictures);
                    continue;
                }
                if (state != TileState.Compiling)
                {
                    Stop(id); // cancelled
                    continue;
                }
                var (status, message) = compilations[id].Poll();
                if (status == CompileStatus.Waiting) continue;
                if (status == CompileStatus.Unavailable)
                {
                    foreach (var other in compilations.Keys.ToList()) Stop(other);
                    model.PreviewsUnavailable(message!);
                    return TickChange.Tiles;
                }
                if (status == CompileStatus.Renderable && Draw(id, compilations[id], (float)time))
                {
                    // Compiler errors of the variants the render used show up once they are compiled.
                    if (compilations[id].Errors() is string late) (status, message) = (CompileStatus.Broken, late);
                    else
                    {
                        model.Ready(id);
                        change = TickChange.Tiles;
                        continue;
                    }
                }
                if (status != CompileStatus.Broken) continue;
                Stop(id);
                // The replacement is a new member: a later tick imports it and queues its preview.
                model.Failed(id, message ?? "the shader has errors");
                change = TickChange.Tiles;
            }
            return change;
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

        private int Pixels => Math.Max(16, (int)Math.Round(Size * EditorGUIUtility.pixelsPerPoint));

        /// <summary>Renders member <paramref name="id"/> with Unity into its tile's texture; false when a shader was still compiling (its picture is kept as it was).</summary>
        private bool Draw(int id, ShaderCompilation compilation, float time)
        {
            var (unityMesh, _, _) = meshes.Get(Mesh);
            var (eye, radius) = meshes.Framing(Mesh);
            bool known = gpu.TryGetValue(id, out var target) && target.width == Pixels;
            if (!known)
            {
                if (target != null) Object.DestroyImmediate(target);
                gpu.Remove(id);
                target = new RenderTexture(Pixels, Pixels, 0) { hideFlags = HideFlags.HideAndDontSave };
            }
            if (!stage.Render(compilation.Material!, unityMesh!, radius, eye, Scene, time, Size, target!))
            {
                if (!known) Object.DestroyImmediate(target);
                return false;
            }
            gpu[id] = target!;
            return true;
        }

        private void Stop(int id)
        {
            if (!compilations.TryGetValue(id, out var compilation)) return;
            compilation.Dispose();
            compilations.Remove(id);
        }

        private static void Forget<T>(Dictionary<int, T> pictures, WindowModel model) where T : Texture
        {
            foreach (var id in pictures.Keys.Where(id => !model.Session.Members.Any(m => m.Id == id)).ToList())
            {
                Object.DestroyImmediate(pictures[id]);
                pictures.Remove(id);
            }
        }

        private static void Drop<T>(Dictionary<int, T> pictures) where T : Texture
        {
            foreach (var picture in pictures.Values) Object.DestroyImmediate(picture);
            pictures.Clear();
        }

        private static TickChange Max(TickChange a, TickChange b) => a > b ? a : b;
    }
}
