#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Upgrade;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Operators
{
    /// <summary>Random preset and constant mutations on real seeds: always valid, always a visible change, within the strength, reproducible.</summary>
    [TestFixture]
    public sealed class MutationTests
    {
        private static readonly IMutation[] All = { new ChangePresetMutation(), new PerturbConstantMutation(), new ReplaceNodeMutation(), new AnimateMutation(), new ShrinkMutation(), new SwapNoiseMutation(),
            new ExpandMutation(new SubtreeGrower(NodeCatalog.Default), 1.0) };

        private static IEnumerable<TestCaseData> Seeds()
        {
            yield return new TestCaseData("seed").SetName("Seed Noise");
            foreach (var file in new[]
            {
                "github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph",
                "github-daniel-ilett-shader-graph-basics-2022-3/IntersectionGlow.shadergraph",
                "github-gamedevbill-Tutorials/CartFire.shadergraph",
            })
                yield return new TestCaseData(file).SetName("Seed " + file);
        }

        private static GraphDocument Load(string seed)
        {
            if (seed == "seed") return GraphDocument.Load(Corpus.SeedGraph);
            var document = GraphDocument.Load(Corpus.PathOf(seed));
            return document.Format == DocumentFormat.Legacy ? LegacyUpgrader.Upgrade(document, null) : document;
        }

        /// <summary>
        /// The shape (node ids and types, edges) of what feeds the blocks on which <paramref name="strength"/>
        /// allows only constants and presets: it must not change, only values and settings may.
        /// </summary>
        private static string GentleShape(GraphDocument document, MutationStrength strength)
        {
            var genome = new GenomeView(document);
            var parts = new List<string>();
            foreach (var block in genome.Blocks.Where(b => !StrengthPolicy.Allows(strength, MutationKind.Replace, b)))
            {
                parts.Add(block.Name + " <- " + (document.EdgeInto(block.Slot.Reference)?.ToString() ?? "its value"));
                foreach (var node in genome.Subtree(block).OrderBy(n => n.Id, StringComparer.Ordinal))
                    parts.Add(node.Id + " " + node.TypeName + " " + string.Join(" ", node.Slots.Select(s => document.EdgeInto(s.Reference)?.ToString() ?? "")));
            }
            return string.Join("\n", parts);
        }

        [TestCaseSource(nameof(Seeds))]
        public void MutantsAreValidVisiblyChangedAndRespectTheStrength(string seed)
        {
            var parent = Load(seed);
            var validator = new GraphValidator(NodeCatalog.Default);
            var mutator = new Mutator(All, NodeCatalog.Default);
            string parentText = parent.ToText();
            int changed = 0;
            for (int i = 0; i < 60; i++)
            {
                var strength = (MutationStrength)(i % 3);
                var (child, operations) = mutator.Mutate(parent, 1 + i % 3, strength, new Random(i));
                Assert.That(parent.ToText(), Is.EqualTo(parentText), "the parent is not changed");
                var errors = validator.Validate(child).Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
                Assert.That(errors, Is.Empty, $"{seed} #{i}: " + string.Join(" | ", errors) + " after " + string.Join("; ", operations));
                Assert.That(GentleShape(child, strength), Is.EqualTo(GentleShape(parent, strength)), $"{seed} #{i} ({strength}) changed the shape of a block it may only tune: " + string.Join("; ", operations));
                if (operations.Count == 0) continue;
                changed++;
                // Each single mutation changes the graph (a later one may undo an earlier one, so check one alone).
                var (single, first) = mutator.Mutate(parent, 1, strength, new Random(1000 + i));
                if (first.Count == 1) Assert.That(single.ToText(), Is.Not.EqualTo(parentText), "a recorded mutation changes the graph: " + first[0]);
            }
            Assert.That(changed, Is.GreaterThan(20), "most draws find something to mutate");
        }

        [Test]
        public void EveryKindOfMutationApplies()
        {
            // Hologram has presets, constants and math nodes; the seed has the noise.
            var parents = new[] { Load("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph"), Load("seed") };
            foreach (var mutation in All)
            {
                var mutator = new Mutator(new[] { mutation }, NodeCatalog.Default);
                var parent = parents.First(p => mutator.Mutate(p, 1, MutationStrength.High, new Random(0)).Operations.Count == 1);
                int applied = Enumerable.Range(0, 10).Count(i => mutator.Mutate(parent, 1, MutationStrength.High, new Random(i)).Operations.Count == 1);
                Assert.That(applied, Is.GreaterThanOrEqualTo(8), $"{mutation.Name} applies to a real graph");
                var (_, operations) = mutator.Mutate(parent, 1, MutationStrength.High, new Random(1));
                Assert.That(operations.Single(), Does.StartWith(mutation.Name + ": "));
            }
        }

        [Test]
        public void AddedNodesGoLeftOfTheirConsumerWithoutOverlapping()
        {
            var parent = Load("seed");
            var old = new HashSet<string>(parent.Nodes.Select(n => n.Id));
            var mutator = new Mutator(new IMutation[] { new AnimateMutation(), new ExpandMutation(new SubtreeGrower(NodeCatalog.Default), 1.0) }, NodeCatalog.Default);
            for (int i = 0; i < 10; i++)
            {
                var (child, operations) = mutator.Mutate(parent, 2, MutationStrength.High, new Random(i));
                var added = child.Nodes.Where(n => !old.Contains(n.Id)).ToList();
                Assert.That(added, Is.Not.Empty, string.Join("; ", operations));
                foreach (var node in added)
                {
                    var (x, y) = node.Position;
                    foreach (var other in child.Nodes.Where(n => n != node && n.Kind != NodeKind.Block))
                    {
                        var (ox, oy) = other.Position;
                        bool overlap = x < ox + 220 && ox < x + 220 && y < oy + 180 && oy < y + 180;
                        Assert.That(overlap, Is.False, $"{node} at ({x}, {y}) overlaps {other} at ({ox}, {oy})");
                    }
                    foreach (var edge in child.Edges.Where(e => e.Output.NodeId == node.Id))
                        Assert.That(x, Is.LessThan(child.FindNode(edge.Input.NodeId)!.Position.X), $"{node} is left of the node it feeds");
                }
            }
        }

        [Test]
        public void PropertyDefaultsArePerturbedWithinTheirSliderRange()
        {
            // Hologram's Base Color and Emission read properties; at high strength they may change.
            var parent = Load("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph");
            var mutator = new Mutator(new IMutation[] { new PerturbConstantMutation() }, NodeCatalog.Default);
            int properties = 0;
            for (int i = 0; i < 40; i++)
            {
                var (child, operations) = mutator.Mutate(parent, 1, MutationStrength.High, new Random(i));
                if (!operations.Single().Contains(": property ")) continue;
                properties++;
                foreach (var property in child.Properties)
                    if (property.Json["m_FloatType"] is JsonNumber type && type.Lexeme == "1" && property.Value is JsonNumber value)
                    {
                        var range = (JsonObject)property.Json["m_RangeValues"]!;
                        Assert.That(value.ToSingle(), Is.InRange(((JsonNumber)range["x"]!).ToSingle(), ((JsonNumber)range["y"]!).ToSingle()));
                    }
            }
            Assert.That(properties, Is.GreaterThan(0), "property defaults are among the constants");
        }

        [Test]
        public void TheSameSeedGivesTheSameBytes()
        {
            var parent = Load("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph");
            var mutator = new Mutator(All, NodeCatalog.Default);
            var a = mutator.Mutate(parent, 3, MutationStrength.High, new Random(99));
            var b = mutator.Mutate(parent, 3, MutationStrength.High, new Random(99));
            Assert.That(a.Child.ToText(), Is.EqualTo(b.Child.ToText()));
            Assert.That(a.Operations, Is.EqualTo(b.Operations));
            Assert.That(a.Operations.Count, Is.EqualTo(3));
        }
    }
}
