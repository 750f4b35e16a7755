using System.Collections.Generic;
using System.Linq;
using ArchUnitNET.Domain;
using ArchUnitNET.Fluent;
using ArchUnitNET.Fluent.Slices;
using ArchUnitNET.Loader;
using ArchUnitNET.NUnit;
using NUnit.Framework;
using static ArchUnitNET.Fluent.ArchRuleDefinition;

namespace Polimi.ShaderEvo.Architecture.Tests
{
    /// <summary>
    /// The core's folders are layers, each using only those before it, in this order: Numerics, Json, Graph, Catalog,
    /// Resave, Validation and Upgrade (neither uses the other), Genome, Operators, Evolution, Preview and Refine (neither uses the other),
    /// Preference, Session, Simulation, Window; no two folders (sub-folders included) use each other, directly or
    /// through a chain; and the core uses nothing of the Unity layer or of Unity.
    /// </summary>
    [TestFixture]
    public sealed class LayerTests
    {
        private const string Core = "Polimi.ShaderEvo.Core";

        /// <summary>The layers, lowest first; the folders of one entry are peers.</summary>
        private static readonly string[][] Layers =
        {
            new[] { "Numerics" }, new[] { "Json" }, new[] { "Graph" }, new[] { "Catalog" }, new[] { "Resave" }, new[] { "Validation", "Upgrade" }, new[] { "Genome" },
            new[] { "Operators" }, new[] { "Evolution" }, new[] { "Preview", "Refine" }, new[] { "Preference" }, new[] { "Session" }, new[] { "Simulation" }, new[] { "Window" },
        };

        private static readonly ArchUnitNET.Domain.Architecture Loaded = new ArchLoader()
            .LoadAssemblies(typeof(Core.PlainJson).Assembly, typeof(Editor.Window.ShaderEvolutionWindow).Assembly)
            .Build();

        /// <summary>The types of <paramref name="folders"/> of the core, their sub-folders included.</summary>
        private static IObjectProvider<IType> Folders(IReadOnlyCollection<string> folders) =>
            Types().That().ResideInNamespaceMatching($@"^{Core.Replace(".", @"\.")}\.({string.Join("|", folders)})(\..+)?$").As(string.Join(", ", folders));

        /// <summary>Every layer below the top, with the folders it may not use: its peers and every layer above it.</summary>
        public static IEnumerable<TestCaseData> LayerCases() => Layers.SelectMany((rank, i) => rank.Select(folder =>
                (Folder: folder, Above: rank.Where(f => f != folder).Concat(Layers.Skip(i + 1).SelectMany(r => r)).ToArray())))
            .Where(c => c.Above.Length > 0)
            .Select(c => new TestCaseData(c.Folder, c.Above).SetName($"{c.Folder} uses no folder above it"));

        [TestCaseSource(nameof(LayerCases))]
        public void ALayerUsesOnlyTheLayersBeforeIt(string folder, string[] above)
        {
            IArchRule rule = Types().That().Are(Folders(new[] { folder })).Should().NotDependOnAny(Folders(above));
            rule.Check(Loaded);
        }

        [Test]
        public void EveryFolderOfTheCoreIsALayer()
        {
            var known = new HashSet<string>(Layers.SelectMany(r => r));
            var folders = Loaded.Types.Select(t => t.Namespace.FullName).Where(n => n.StartsWith(Core + ".")).Select(n => n.Substring(Core.Length + 1).Split('.')[0]).Distinct();
            Assert.That(folders.Where(f => !known.Contains(f)), Is.Empty, "a new folder needs its place in the layer order");
        }

        [Test]
        public void NoTwoFoldersUseEachOther()
        {
            IArchRule rule = SliceRuleDefinition.Slices().Matching(Core + ".(**)").Should().BeFreeOfCycles();
            rule.Check(Loaded);
        }

        [Test]
        public void TheCoreUsesNothingOfUnityOrTheUnityLayer()
        {
            var unity = Types().That().ResideInNamespaceMatching(@"^(UnityEngine|UnityEditor|Polimi\.ShaderEvo\.Editor)(\..+)?$").As("Unity and the Unity layer");
            IArchRule rule = Types().That().ResideInNamespaceOrBelow(Core).Should().NotDependOnAny(unity);
            rule.Check(Loaded);
        }
    }
}
