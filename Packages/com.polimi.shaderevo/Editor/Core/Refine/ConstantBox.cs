#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Refine
{
    /// <summary>
    /// A tile's constants as a continuous box, normalised to [0, 1]^d: one coordinate per component of every constant a
    /// constant mutation may move (<see cref="PerturbConstantMutation.Candidates"/>: unlocked values, vectors, colours without
    /// their alpha, property defaults), each over its range (the leaf's bounds, or ±max(1, 2|v|) around the tile's value when
    /// it has none). A point of the box is a copy of the tile with only those values changed: the same nodes, edges and
    /// settings, so a variant is always as valid as the tile (in Unity, a property change needs no recompile).
    /// </summary>
    public sealed class ConstantBox
    {
        private readonly GraphDocument tile;
        private readonly NodeCatalog catalog;
        private readonly BlockLocks locks;
        private readonly IReadOnlyList<Dimension> dimensions;

        private ConstantBox(GraphDocument tile, NodeCatalog catalog, BlockLocks locks, IReadOnlyList<Dimension> dimensions)
        {
            this.tile = tile;
            this.catalog = catalog;
            this.locks = locks;
            this.dimensions = dimensions;
            Origin = dimensions.Select(d => d.Origin).ToArray();
        }

        /// <summary>How many coordinates the box has.</summary>
        public int Dimensions => dimensions.Count;

        /// <summary>What each coordinate is, for a person (<c>BaseColor: Color node color.g</c>).</summary>
        public IReadOnlyList<string> Names => dimensions.Select(d => d.Name).ToList();

        /// <summary>The tile's own point (a point there gives the tile's values back exactly).</summary>
        public double[] Origin { get; }

        /// <summary>The box of <paramref name="tile"/>'s constants outside the blocks of <paramref name="locks"/>.</summary>
        public static ConstantBox Of(GraphDocument tile, BlockLocks locks, NodeCatalog? catalog = null)
        {
            catalog ??= NodeCatalog.Default;
            var copy = GraphEdits.Copy(tile, new Random(0));
            var found = new List<Dimension>();
            foreach (var leaf in Leaves(copy, catalog, locks))
            {
                if (leaf.Value is JsonNumber number) found.Add(Dimension.For(leaf, null, number.ToSingle()));
                else if (leaf.Value is JsonObject components)
                    foreach (var member in components.Members)
                        if (member.Key != "a" && member.Value is JsonNumber component) found.Add(Dimension.For(leaf, member.Key, component.ToSingle()));
            }
            return new ConstantBox(copy, catalog, locks, found);
        }

        /// <summary>A copy of the tile with its constants at <paramref name="point"/> (rounded to 4 decimals, as mutations round them).</summary>
        /// <exception cref="ArgumentException">The point is not of this box.</exception>
        public GraphDocument At(double[] point)
        {
            if (point.Length != Dimensions) throw new ArgumentException($"a point of this box has {Dimensions} coordinates, not {point.Length}", nameof(point));
            var variant = GraphEdits.Copy(tile, new Random(0));
            var leaves = Leaves(variant, catalog, locks);
            int next = 0;
            foreach (var leaf in leaves)
            {
                if (leaf.Value is JsonNumber)
                {
                    leaf.Owner.Set(leaf.Key, dimensions[next].Value(point[next]));
                    next++;
                    continue;
                }
                var moved = new JsonObject();
                foreach (var member in ((JsonObject)leaf.Value).Members)
                {
                    bool coordinate = member.Key != "a" && member.Value is JsonNumber;
                    moved.Set(member.Key, coordinate ? dimensions[next].Value(point[next++]) : member.Value.Clone());
                }
                leaf.Owner.Set(leaf.Key, moved);
            }
            if (next != Dimensions) throw new InvalidOperationException("the tile's constants changed under its box");
            return variant;
        }

        /// <summary>The coordinates at which <paramref name="point"/> differs from <paramref name="from"/>, as "name a -> b" lines (a variant's record).</summary>
        public IReadOnlyList<string> Changes(double[] from, double[] point) => Enumerable.Range(0, Dimensions)
            .Where(i => from[i] != point[i])
            .Select(i => $"{dimensions[i].Name} {Describe(dimensions[i].Value(from[i]))} -> {Describe(dimensions[i].Value(point[i]))}").ToList();

        private static string Describe(JsonNumber number) => number.ToSingle().ToString("0.####", CultureInfo.InvariantCulture);

        private static List<Leaf> Leaves(GraphDocument document, NodeCatalog catalog, BlockLocks locks) =>
            PerturbConstantMutation.Candidates(new MutationContext(document, catalog, MutationStrength.Medium, new Random(0), locks));

        /// <summary>One coordinate: a component of a constant, its range and the tile's value.</summary>
        private sealed class Dimension
        {
            private readonly double low, high;
            private readonly JsonNumber original;

            private Dimension(string name, double low, double high, JsonNumber original, double origin)
            {
                Name = name;
                this.low = low;
                this.high = high;
                this.original = original;
                Origin = origin;
            }

            public string Name { get; }

            public double Origin { get; }

            public static Dimension For(Leaf leaf, string? component, float value)
            {
                double low = leaf.Low, high = leaf.High;
                if (leaf.Relative)
                {
                    double reach = Math.Max(1.0, 2 * Math.Abs(value));
                    (low, high) = (value - reach, value + reach);
                }
                var number = component == null ? (JsonNumber)leaf.Value : (JsonNumber)((JsonObject)leaf.Value)[component]!;
                double origin = high > low ? SequentialLineSearch.Coordinate((value - low) / (high - low)) : 0;
                return new Dimension(leaf.Description + (component == null ? "" : "." + component), low, high, (JsonNumber)number.Clone(), origin);
            }

            /// <summary>The value at coordinate <paramref name="x"/>: the tile's own at its origin, else the range's point, rounded.</summary>
            public JsonNumber Value(double x) => x == Origin ? (JsonNumber)original.Clone() : JsonNumber.FromFloat((float)Math.Round(low + x * (high - low), 4));
        }
    }
}
