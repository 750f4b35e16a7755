#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Applies mutations to a copy of a graph, keeping only results that validate: a mutation whose
    /// result has an error is undone and another is drawn (up to a bound), all from the one seeded
    /// RNG, so a seed reproduces the same bytes.
    /// </summary>
    public sealed class Mutator
    {
        private const int AttemptsPerMutation = 8;
        private readonly IReadOnlyList<IMutation> mutations;
        private readonly NodeCatalog catalog;
        private readonly GraphValidator validator;

        /// <summary>A mutator drawing from <paramref name="mutations"/>.</summary>
        public Mutator(IReadOnlyList<IMutation> mutations, NodeCatalog catalog)
        {
            if (mutations == null || mutations.Count == 0) throw new ArgumentException("at least one mutation is needed", nameof(mutations));
            this.mutations = mutations;
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            validator = new GraphValidator(catalog);
        }

        /// <summary>
        /// <paramref name="count"/> mutations of a copy of <paramref name="parent"/> (which is not changed),
        /// none changing what feeds a block of <paramref name="locks"/>; the operations list says what
        /// each did. Fewer are applied when the graph offers nothing more.
        /// </summary>
        public (GraphDocument Child, IReadOnlyList<string> Operations) Mutate(GraphDocument parent, int count, MutationStrength strength, Random random, BlockLocks? locks = null)
        {
            var operations = new List<string>();
            // Working copies are made as needed; the parent itself is never edited.
            var current = parent;
            for (int i = 0; i < count; i++)
            {
                // A mutation that finds nothing to change is not drawn again for this one and costs no
                // attempt, so a graph with little to change (a low strength, locks) still gets what it has.
                // It left the graph as it was (IMutation's contract), so the same working copy serves the next draw.
                var open = new List<IMutation>(mutations);
                GraphDocument? trial = null;
                for (int attempt = 0; attempt < AttemptsPerMutation && open.Count > 0;)
                {
                    trial ??= GraphEdits.Copy(current, random);
                    var mutation = open[random.Next(open.Count)];
                    string? record = mutation.Apply(new MutationContext(trial, catalog, strength, random, locks));
                    if (record == null)
                    {
                        open.Remove(mutation);
                        continue;
                    }
                    attempt++;
                    if (!validator.IsValid(trial))
                    {
                        trial = null;
                        continue;
                    }
                    current = trial;
                    operations.Add(record);
                    break;
                }
            }
            return (ReferenceEquals(current, parent) ? GraphEdits.Copy(parent, random) : current, operations);
        }
    }
}
