#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Package
{
    /// <summary>
    /// The "Preview Scenes" sample: Unity YAML whose every reference resolves, so that the scenes open
    /// in a URP project with nothing missing. Unity itself cannot be run here; these are the checks
    /// that can be made on the text.
    /// </summary>
    public class SamplePreviewSceneTests
    {
        /// <summary>Unity's built-in resources: the "e" guid holds meshes such as the sphere (10207), the "f" guid extra resources.</summary>
        private static readonly string[] BuiltIn = { "0000000000000000e000000000000000", "0000000000000000f000000000000000" };

        /// <summary>
        /// GUIDs of URP 14 assets the materials use, from the .meta files URP ships. Both appear in materials Unity
        /// 2022.3.3f1 wrote with URP 14.0.8 (github.com/Aalegre-Enti/ModelViewer_URP, Assets/ModelViewer/Materials/DefaultMaterial.mat).
        /// </summary>
        private static readonly Dictionary<string, string> Urp = new Dictionary<string, string>
        {
            // Packages/com.unity.render-pipelines.universal/Shaders/Lit.shader.meta (also kept by the
            // github.com/StressLevelZero/Custom-URP fork, Shaders/Lit.shader.meta).
            ["933532a4fcc9baf4fa0491de14d08ed7"] = "URP Lit shader",
            // Packages/com.unity.render-pipelines.universal/Editor/AssetVersion.cs: the version stamp URP
            // keeps in every material it has upgraded (version 7 in URP 14).
            ["d0353a89b1f911e48b9e16bdc9f2e058"] = "URP AssetVersion script",
        };

        private static string Samples => Path.Combine(Corpus.PackageRoot(), "Samples~");

        private static string Folder => Path.Combine(Samples, "Preview Scenes");

        private static IEnumerable<string> YamlFiles() =>
            Directory.EnumerateFiles(Folder, "*.unity", SearchOption.AllDirectories)
                .Concat(Directory.EnumerateFiles(Folder, "*.mat", SearchOption.AllDirectories))
                .OrderBy(f => f, StringComparer.Ordinal);

        private static IEnumerable<TestCaseData> YamlCases() =>
            YamlFiles().Select(f => new TestCaseData(f).SetName("TheFileIsResolvableUnityYaml(" + Path.GetFileName(f) + ")"));

        /// <summary>The GUIDs a sample file may point at inside the package: the runtime scripts and the sample's own assets.</summary>
        private static HashSet<string> PackageGuids()
        {
            var root = Corpus.PackageRoot();
            var metas = Directory.EnumerateFiles(Path.Combine(root, "Runtime"), "*.meta", SearchOption.AllDirectories)
                .Concat(Directory.EnumerateFiles(Folder, "*.meta", SearchOption.AllDirectories));
            return new HashSet<string>(metas.Select(Guid), StringComparer.Ordinal);
        }

        private static string Guid(string meta) =>
            File.ReadAllLines(meta).First(l => l.StartsWith("guid: ", StringComparison.Ordinal)).Substring("guid: ".Length).Trim();

        [Test]
        public void TheSampleHoldsTheFourPreviewScenes()
        {
            var names = Directory.GetFiles(Folder, "*.unity").Select(Path.GetFileNameWithoutExtension).OrderBy(n => n, StringComparer.Ordinal);
            Assert.That(names, Is.EqualTo(new[] { "Checkerboard Floor", "Cornell Box", "Dark Room", "Default" }));
        }

        [TestCaseSource(nameof(YamlCases))]
        public void TheFileIsResolvableUnityYaml(string path)
        {
            var file = UnityYamlFile.Read(path);
            string name = Path.GetFileName(path);
            Assert.That(file.Preamble, Is.EqualTo(new[] { "%YAML 1.1", "%TAG !u! tag:unity3d.com,2011:" }), name);
            Assert.That(file.MalformedHeaders, Is.Empty, name);
            Assert.That(file.Documents, Is.Not.Empty, name);
            var ids = file.Documents.Select(d => d.FileId).ToList();
            Assert.That(ids, Is.Unique, $"{name}: file IDs within a file");
            Assert.That(file.Documents.All(d => d.TypeName != null && Regex.IsMatch(d.TypeName, "^[A-Za-z]+$")), Is.True, $"{name}: each document starts with its type");

            var references = file.References().ToList();
            Assert.That(references.Count(r => r.Guid != null), Is.EqualTo(file.GuidMentions()), $"{name}: every guid sits in a one-line reference");
            var dangling = references.Where(r => r.Guid == null && r.FileId != 0 && !ids.Contains(r.FileId)).Select(r => $"{r.In.TypeName} &{r.In.FileId} -> {r.FileId}");
            Assert.That(dangling, Is.Empty, $"{name}: local references resolve");
            var known = PackageGuids();
            var unknown = references.Where(r => r.Guid != null && !BuiltIn.Contains(r.Guid) && !Urp.ContainsKey(r.Guid) && !known.Contains(r.Guid))
                .Select(r => $"{r.In.TypeName} &{r.In.FileId} -> {r.Guid}");
            Assert.That(unknown, Is.Empty, $"{name}: asset references are built-in, URP's, or the package's");
        }

        [Test]
        public void EachSceneHasACameraALightAndTheSphereOnATurntable()
        {
            string turntable = Guid(Path.Combine(Corpus.PackageRoot(), "Runtime", "Turntable.cs.meta"));
            foreach (var path in Directory.GetFiles(Folder, "*.unity"))
            {
                var scene = UnityYamlFile.Read(path);
                string name = Path.GetFileName(path);
                Assert.That(scene.Documents.Count(d => d.ClassId == 20), Is.EqualTo(1), $"{name}: one camera");
                Assert.That(scene.Documents.Count(d => d.ClassId == 108), Is.GreaterThanOrEqualTo(1), $"{name}: a light");
                var sphere = scene.Documents.Single(d => d.ClassId == 33 && d.Field("m_Mesh") == "{fileID: 10207, guid: 0000000000000000e000000000000000, type: 0}");
                var onSphere = scene.Documents.Where(d => d.Field("m_GameObject") == sphere.Field("m_GameObject")).ToList();
                Assert.That(onSphere.Any(d => d.ClassId == 114 && d.Field("m_Script") == $"{{fileID: 11500000, guid: {turntable}, type: 3}}"), Is.True, $"{name}: the sphere turns");
                Assert.That(onSphere.Any(d => d.ClassId == 23), Is.True, $"{name}: the sphere is drawn");
                Assert.That(scene.Documents.Last().TypeName, Is.EqualTo("SceneRoots"), $"{name}: Unity 2022.3 ends a scene with its roots");
            }
        }

        [Test]
        public void TheDarkRoomLightCirclesTheSphere()
        {
            var scene = UnityYamlFile.Read(Path.Combine(Folder, "Dark Room.unity"));
            string circling = Guid(Path.Combine(Corpus.PackageRoot(), "Runtime", "CirclingLight.cs.meta"));
            var component = scene.Documents.Single(d => d.ClassId == 114 && d.Field("m_Script") == $"{{fileID: 11500000, guid: {circling}, type: 3}}");
            var light = scene.Documents.Single(d => d.ClassId == 108);
            Assert.That(light.Field("m_Type"), Is.EqualTo("2"), "a point light");
            Assert.That(light.Field("m_GameObject"), Is.EqualTo(component.Field("m_GameObject")), "the component moves the light");
            var sphereObject = scene.Documents.Single(d => d.ClassId == 33 && d.Field("m_Mesh")!.StartsWith("{fileID: 10207,", StringComparison.Ordinal)).Field("m_GameObject");
            var sphereTransform = scene.Documents.Single(d => d.ClassId == 4 && d.Field("m_GameObject") == sphereObject);
            Assert.That(component.Field("target"), Is.EqualTo($"{{fileID: {sphereTransform.FileId}}}"));
            // The editor preview's circle: radius 1.8 and height 0.6 object radii (the sphere's radius is 0.5), one turn per 2π seconds.
            Assert.That(component.Field("radius"), Is.EqualTo("0.9"));
            Assert.That(component.Field("height"), Is.EqualTo("0.3"));
            Assert.That(component.Field("period"), Is.EqualTo("6.2831855"));
        }

        [Test]
        public void EveryFileInTheSamplesHasAMetaWithAUniqueGuid()
        {
            // The sample folders themselves are renamed on import, so only what is inside them needs a meta.
            var entries = Directory.GetDirectories(Samples)
                .SelectMany(sample => Directory.EnumerateFileSystemEntries(sample, "*", SearchOption.AllDirectories))
                .Where(e => !e.EndsWith(".meta", StringComparison.Ordinal))
                .ToList();
            Assert.That(entries.Where(e => !File.Exists(e + ".meta")), Is.Empty, "entries without a .meta");
            var metas = Directory.EnumerateFiles(Samples, "*.meta", SearchOption.AllDirectories).ToList();
            Assert.That(metas.Where(m => !File.Exists(m.Substring(0, m.Length - 5)) && !Directory.Exists(m.Substring(0, m.Length - 5))), Is.Empty, "metas without their asset");
            var guids = metas.Select(Guid).ToList();
            Assert.That(guids.All(g => Regex.IsMatch(g, "^[0-9a-f]{32}$")), Is.True);
            Assert.That(guids, Is.Unique);
            Assert.That(entries.Where(Directory.Exists).All(d => File.ReadAllText(d + ".meta").Contains("folderAsset: yes")), Is.True, "folder metas");
        }

        [Test]
        public void PackageJsonListsBothSamplesAndTheyExist()
        {
            // A line-based look at package.json: the core tests have no JSON library in Unity.
            string manifest = File.ReadAllText(Path.Combine(Corpus.PackageRoot(), "package.json"));
            var paths = Regex.Matches(manifest, "\"path\": \"([^\"]+)\"").Cast<Match>().Select(m => m.Groups[1].Value).ToList();
            Assert.That(paths, Is.EqualTo(new[] { "Samples~/Seeds", "Samples~/Preview Scenes" }));
            foreach (var path in paths)
                Assert.That(Directory.Exists(Path.Combine(Corpus.PackageRoot(), path)), Is.True, path);
            Assert.That(manifest, Does.Contain("\"displayName\": \"Preview Scenes\""));
        }
    }
}
