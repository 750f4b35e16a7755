#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Session;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Operators.PropertyTests
{
    /// <summary>
    /// Offspring of every multi-JSON corpus seed older than Shader Graph 14 have only object shapes stock
    /// Unity 2022.2/2022.3 wrote in the corpus (read from those files' text), HDRP's targets and data
    /// objects included, and blackboard inputs at versions those files have; objects no list of the
    /// graph owns are left as written.
    /// </summary>
    [TestFixture]
    public sealed class OlderSeedsOffspringTests
    {
        /// <summary>An object's members in order; for a blackboard input also its version, which Unity raises on load.</summary>
        private static string Keys(JsonObject json)
        {
            string keys = string.Join(",", json.Members.Select(m => m.Key));
            string type = TypeOf(json);
            bool input = type.EndsWith("ShaderProperty", StringComparison.Ordinal) || type.EndsWith("ShaderKeyword", StringComparison.Ordinal);
            return input ? keys + " version " + ((json["m_SGVersion"] as JsonNumber)?.Lexeme ?? "none") : keys;
        }

        private static string TypeOf(JsonObject json) => (json["m_Type"] as JsonString)?.Value ?? "";

        /// <summary>The graph's objects; those no list of the graph owns are not part of the shader, and stay as written.</summary>
        private static IEnumerable<JsonObject> Objects(GraphDocument document) =>
            new[] { document.Root.Json }.Concat(document.AllObjects.Except(document.UnownedObjects).Select(o => o.Json));

        /// <summary>
        /// An input at a version above every one Unity 2022 wrote (a file from a newer Unity): Unity keeps a
        /// version it does not know, so only its members are compared.
        /// </summary>
        private static bool Newer(JsonObject json, HashSet<string> shapes)
        {
            string keys = Keys(json);
            int at = keys.LastIndexOf(" version ", StringComparison.Ordinal);
            if (at < 0 || !int.TryParse(keys.Substring(at + 9), out int version)) return false;
            var known = shapes.Where(k => k.StartsWith(keys.Substring(0, at) + " version ", StringComparison.Ordinal)).ToList();
            return known.Count > 0 && known.All(k => int.TryParse(k.Substring(at + 9), out int v) && v < version);
        }

        [Test]
        public void OffspringOfOlderSeedsHaveOnlyShapesUnity2022Wrote()
        {
            var shapes = new Dictionary<string, HashSet<string>>(StringComparer.Ordinal);
            foreach (var row in Corpus.Manifest())
            {
                if (row.Value["format"] != "multijson" || !row.Value["project_unity_version"].StartsWith("2022.", StringComparison.Ordinal)) continue;
                var document = GraphDocument.Load(Corpus.PathOf(row.Key));
                var stock = document.Nodes.Where(n => n.TypeName.StartsWith("UnityEditor.", StringComparison.Ordinal)).ToList();
                if (stock.Count == 0 || stock.Any(n => n.Json["m_DismissedVersion"] == null || n.Json["m_NodeLOD"] != null)) continue;
                foreach (var json in Objects(document))
                {
                    if (!shapes.TryGetValue(TypeOf(json), out var set)) shapes[TypeOf(json)] = set = new HashSet<string>(StringComparer.Ordinal);
                    set.Add(Keys(json));
                }
            }
            var validator = new GraphValidator(NodeCatalog.Default);
            var catalog = NodeCatalog.Default;
            var mutator = new Mutator(StandardMutations.Create(catalog, 1.0), catalog);
            int seeds = 0, offspring = 0, hdrp = 0, index = 0;
            var wrong = new List<string>();
            foreach (var file in Corpus.RelativeFiles())
            {
                if (!file.EndsWith(".shadergraph", StringComparison.OrdinalIgnoreCase)) continue;
                var read = GraphDocument.Load(Corpus.PathOf(file));
                // Older than Shader Graph 14: graph version below 3, or nodes without m_DismissedVersion.
                bool older = read.Format == DocumentFormat.MultiJson && read.Nodes.Any()
                    && ((read.Root.Json["m_SGVersion"] as JsonNumber)?.Lexeme != "3" || read.Nodes.First().Json["m_DismissedVersion"] == null);
                if (!older) continue;
                GraphDocument seed;
                try
                {
                    seed = SeedLoader.Load(Corpus.PathOf(file), validator);
                }
                catch (EvolutionException)
                {
                    continue; // seeds the loader refuses have no offspring
                }
                seeds++;
                foreach (var strength in new[] { MutationStrength.Low, MutationStrength.High })
                {
                    var child = mutator.Mutate(seed, 3, strength, new Random(index++)).Child;
                    offspring++;
                    var off = Objects(child).Where(j => shapes.TryGetValue(TypeOf(j), out var set) && !set.Contains(Keys(j)) && !Newer(j, set)).ToList();
                    hdrp += Objects(child).Count(j => TypeOf(j).StartsWith("UnityEditor.Rendering.HighDefinition.", StringComparison.Ordinal) && shapes.ContainsKey(TypeOf(j)));
                    foreach (var json in off.Take(1))
                        wrong.Add($"{file}, {strength} mutant: {TypeOf(json)} {Keys(json)}");
                }
            }
            TestContext.Out.WriteLine($"{seeds} seeds older than Shader Graph 14, {offspring} offspring ({hdrp} HDRP objects of checked types): {wrong.Count} with a shape Unity 2022 never wrote");
            Assert.That(seeds, Is.GreaterThan(40));
            Assert.That(wrong, Is.Empty, string.Join("\n", wrong.Take(20)));
        }
    }
}
