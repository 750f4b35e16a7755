#nullable enable
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>The version table agrees with what Unity 2022.3 and Unity 6 wrote in the corpus.</summary>
    [TestFixture]
    public sealed class SgVersionsTests
    {
        [Test]
        public void NoObjectOfARecentFileIsNewerThanTheTable()
        {
            var recent = Corpus.Manifest()
                // Tuanjie (Unity China) adds its own types and versions; the table is for Unity's.
                .Where(r => r.Value["format"] == "multijson" && !r.Value["source"].Contains("Tuanjie") && (r.Value["project_unity_version"].StartsWith("2022.3") || r.Value["project_unity_version"].StartsWith("6000")))
                .Select(r => r.Key)
                .ToList();
            Assert.That(recent.Count, Is.GreaterThan(20), "the corpus has files saved by Unity 2022.3 and Unity 6");
            int checkedObjects = 0, atLatest = 0;
            foreach (var file in recent)
            {
                var document = GraphDocument.Load(Corpus.PathOf(file));
                foreach (var obj in document.AllObjects.Where(o => !o.TypeName.StartsWith("UnityEditor.ShaderGraph.GraphData")))
                {
                    int latest = SgVersions.Latest(obj.TypeName);
                    Assert.That(obj.SgVersion, Is.LessThanOrEqualTo(latest), $"{file}: {obj} has m_SGVersion {obj.SgVersion}, above the table's {latest}");
                    checkedObjects++;
                    if (latest > 0 && obj.SgVersion == latest) atLatest++;
                }
            }
            Assert.That(atLatest, Is.GreaterThan(100), "versioned types do appear at their latest version");
            Assert.That(checkedObjects, Is.GreaterThan(5000));
        }
    }
}
