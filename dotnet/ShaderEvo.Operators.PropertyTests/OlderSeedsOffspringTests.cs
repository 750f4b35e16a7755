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
    /// Unity 2022.2/2022.3 wrote in the corpus (<see cref="Unity2022Shapes"/>), HDRP's targets and data
    /// objects included, and blackboard inputs at versions those files have.
    /// </summary>
    [TestFixture]
    public sealed class OlderSeedsOffspringTests
    {
        [Test]
        public void OffspringOfOlderSeedsHaveOnlyShapesUnity2022Wrote()
        {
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
                    hdrp += Unity2022Shapes.Objects(child).Select(Unity2022Shapes.TypeOf)
                        .Count(type => type.StartsWith("UnityEditor.Rendering.HighDefinition.", StringComparison.Ordinal) && Unity2022Shapes.Knows(type));
                    foreach (var json in Unity2022Shapes.NeverWrote(child).Take(1))
                        wrong.Add($"{file}, {strength} mutant: {Unity2022Shapes.TypeOf(json)} {Unity2022Shapes.Shape(json)}");
                }
            }
            TestContext.Out.WriteLine($"{seeds} seeds older than Shader Graph 14, {offspring} offspring ({hdrp} HDRP objects of checked types): {wrong.Count} with a shape Unity 2022 never wrote");
            Assert.That(seeds, Is.GreaterThan(40));
            Assert.That(wrong, Is.Empty, string.Join("\n", wrong.Take(20)));
        }
    }
}
