#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution.Baseline
{
    /// <summary>
    /// The original tool's algorithm (anchors §1.3), re-implemented as a baseline: generational, the whole
    /// population replaced at every generation by children of the individuals the user marked. None
    /// marked: a fresh random population (blank graphs, lit or unlit 50/50, then mutated); one: mutated
    /// clones; two: crossover children (<see cref="BlockPointCrossover"/>); more: crossover children of
    /// random distinct pairs of them. Every child then gets <see cref="EvolutionSettings.MutationsPerOffspring"/>
    /// mutations (<see cref="BaselineMutator"/>) and all its constants re-drawn from its inherited ranges
    /// (<see cref="ConstantGenes"/>). No fitness, tournament, elitism or copy check. Every draw comes from the one generator given.
    /// </summary>
    public sealed class BaselineBreeder
    {
        private readonly BlockPointCrossover crossover;
        private readonly IReadOnlyList<GraphDocument> library;
        private readonly NodeCatalog catalog;

        /// <summary>A baseline breeding with <paramref name="catalog"/>'s nodes and grafting from <paramref name="library"/> (the original's reference graphs).</summary>
        public BaselineBreeder(NodeCatalog catalog, IReadOnlyList<GraphDocument> library)
        {
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            this.library = library ?? throw new ArgumentNullException(nameof(library));
            crossover = new BlockPointCrossover(catalog);
        }

        /// <summary>
        /// The first generation: the seeds unchanged, then mutated clones of them in turn (as if the user had
        /// marked each) up to the population size. The original never read its seed field; this is how it is wired here.
        /// </summary>
        public BaselineGeneration Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random)
        {
            if (seeds.Count == 0) throw new EvolutionException("cannot start the baseline: it needs at least one seed graph");
            if (seeds.Count > settings.PopulationSize) throw new EvolutionException($"cannot start: {seeds.Count} seeds do not fit in a population of {settings.PopulationSize}");
            var population = new Population();
            var genes = new Dictionary<int, ConstantGenes>();
            var seedMembers = new List<Individual>();
            foreach (var seed in seeds)
            {
                var individual = new Individual(population.TakeId(), seed.Document, Array.Empty<int>(), new[] { "seed " + seed.Name }, 0);
                population.Add(individual);
                seedMembers.Add(individual);
                genes[individual.Id] = ConstantGenes.First(seed.Document);
            }
            var mutator = Mutator(settings);
            for (int i = 0; population.Members.Count < settings.PopulationSize; i++)
            {
                var parent = seedMembers[i % seedMembers.Count];
                var (child, childGenes) = Clone(parent, genes[parent.Id], mutator, settings, random, 0, population);
                population.Add(child);
                genes[child.Id] = childGenes;
            }
            return new BaselineGeneration(population, genes);
        }

        /// <summary>
        /// The next generation from <paramref name="current"/>, the user having marked <paramref name="marked"/>
        /// (member ids): every member is replaced, in its place on the screen.
        /// </summary>
        /// <exception cref="EvolutionException">A marked id is not a member.</exception>
        public BaselineGeneration Next(BaselineGeneration current, IReadOnlyList<int> marked, EvolutionSettings settings, Random random)
        {
            var population = current.Population;
            var parents = marked.Distinct().Select(id => population.Member(id)
                ?? throw new EvolutionException($"#{id} is not in the population (members: {string.Join(", ", population.Members.Select(m => m.Id))})")).ToList();
            int step = population.Step + 1;
            int size = population.Members.Count;
            var mutator = Mutator(settings);
            var children = new List<(Individual Child, ConstantGenes Genes)>();
            if (parents.Count == 0)
                while (children.Count < size) children.Add(Fresh(mutator, settings, random, step, population));
            else if (parents.Count == 1)
                while (children.Count < size) children.Add(Clone(parents[0], current.Genes[parents[0].Id], mutator, settings, random, step, population));
            else
                while (children.Count < size)
                {
                    // Two marked: always that pair; more: a random distinct pair for each crossover.
                    int i = 0, j = 1;
                    if (parents.Count > 2)
                    {
                        i = random.Next(parents.Count);
                        j = random.Next(parents.Count - 1);
                        if (j >= i) j++;
                    }
                    foreach (var child in Crossed(parents[i], parents[j], current, mutator, settings, random, step, population))
                        if (children.Count < size) children.Add(child);
                }
            var leaving = population.Members.ToList();
            var genes = new Dictionary<int, ConstantGenes>();
            for (int k = 0; k < size; k++)
            {
                population.Replace(leaving[k], children[k].Child);
                genes[children[k].Child.Id] = children[k].Genes;
            }
            foreach (var gone in leaving) gone.Document = null;
            population.Step = step;
            return new BaselineGeneration(population, genes);
        }

        private BaselineMutator Mutator(EvolutionSettings settings) =>
            new BaselineMutator(catalog, library, settings.Expansion ? settings.ExpansionProbability : 0);

        private (Individual, ConstantGenes) Clone(Individual parent, ConstantGenes parentGenes, BaselineMutator mutator, EvolutionSettings settings, Random random, int step, Population population)
        {
            var copy = GraphEdits.Copy(parent.Document!, random);
            return Finish(copy, ConstantGenes.FromParent(copy, parentGenes, parent.Document!), new[] { parent.Id }, new List<string> { $"clone of {parent}" }, mutator, settings, random, step, population);
        }

        private IEnumerable<(Individual, ConstantGenes)> Crossed(Individual a, Individual b, BaselineGeneration current, BaselineMutator mutator, EvolutionSettings settings, Random random, int step, Population population)
        {
            var (first, second, cut) = crossover.Cross(a.Document!, b.Document!, random);
            var shared = BlockPointCrossover.SharedBlocks(a.Document!, b.Document!);
            string how = cut == 0 ? "no cut possible: copies" : $"cut before {shared[cut]} ({cut} of {shared.Count} blocks)";
            var ga = current.Genes[a.Id];
            var gb = current.Genes[b.Id];
            yield return Finish(first, ConstantGenes.Cross(first, ga, gb, random), new[] { a.Id, b.Id }, new List<string> { $"single-point crossover of {a} with {b}, {how}" }, mutator, settings, random, step, population);
            yield return Finish(second, ConstantGenes.Cross(second, gb, ga, random), new[] { b.Id, a.Id }, new List<string> { $"single-point crossover of {b} with {a}, {how}" }, mutator, settings, random, step, population);
        }

        private (Individual, ConstantGenes) Fresh(BaselineMutator mutator, EvolutionSettings settings, Random random, int step, Population population)
        {
            bool lit = random.Next(2) == 0;
            var blank = GraphTemplate.New(settings.Pipeline, lit, "Random.shadergraph", new SeededIdSource(random));
            blank = GraphDocument.Parse(blank.ToText(), blank.FilePath);
            return Finish(blank, ConstantGenes.First(blank), Array.Empty<int>(), new List<string> { $"blank {(lit ? "lit" : "unlit")} graph" }, mutator, settings, random, step, population);
        }

        /// <summary>Mutations, then the genes carried to the edited graph and every constant re-drawn from them.</summary>
        private (Individual, ConstantGenes) Finish(GraphDocument graph, ConstantGenes genes, IReadOnlyList<int> parents, List<string> operations, BaselineMutator mutator,
            EvolutionSettings settings, Random random, int step, Population population)
        {
            var (mutated, lines) = mutator.Mutate(graph, genes, settings.MutationsPerOffspring, settings.Strength, random);
            operations.AddRange(lines);
            var final = genes.Follow(mutated);
            final.Redraw(mutated, random);
            operations.Add($"constants re-drawn from their ranges ({final.Count})");
            return (new Individual(population.TakeId(), mutated, parents, operations, step), final);
        }
    }
}
