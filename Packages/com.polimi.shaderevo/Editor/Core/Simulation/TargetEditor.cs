#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// Makes a benchmark target reachable by construction: a seed changed by a given number of random edits of
    /// one mode's own operators (<see cref="IBreedingScheme.Mutator"/>), under a generator of its own, so the
    /// target is a graph that mode's search could breed and the edits that made it are on record. An edit is
    /// one call of the mode's mutator on the target in the making as an offspring of no parents, at a strength
    /// drawn uniformly per edit (so every level's operators and scopes are in play: the baseline's are per
    /// level, not cumulative), with expansion on; it counts when it changes the graph's fingerprint. For the
    /// baseline such a call is one of its four mutations followed by the re-draw of the constants that have a
    /// range, as each of its children gets. A result that does not validate is made again from the seed.
    /// </summary>
    public sealed class TargetEditor
    {
        /// <summary>How many times a target is made again from its seed before it is given up.</summary>
        public const int Tries = 4;

        private static readonly MutationStrength[] Strengths = { MutationStrength.Low, MutationStrength.Medium, MutationStrength.High };

        private readonly IBreedingScheme scheme;
        private readonly GraphValidator validator;
        private readonly EvolutionSettings settings;

        /// <summary>An editor using <paramref name="scheme"/>'s operators; results are checked by <paramref name="validator"/>.</summary>
        public TargetEditor(IBreedingScheme scheme, GraphValidator validator)
        {
            this.scheme = scheme ?? throw new ArgumentNullException(nameof(scheme));
            this.validator = validator ?? throw new ArgumentNullException(nameof(validator));
            settings = new EvolutionSettings { Mode = scheme.Mode, Expansion = true };
        }

        /// <summary>
        /// <paramref name="seed"/> (not changed) after <paramref name="edits"/> edits drawn from a generator seeded
        /// with <paramref name="rng"/>, with what each did; null when no valid graph with that many edits could be made.
        /// </summary>
        public (GraphDocument Graph, IReadOnlyList<string> Operations)? Edit(GraphDocument seed, int edits, int rng)
        {
            if (edits < 1) throw new ArgumentOutOfRangeException(nameof(edits), edits, "a target needs at least one edit");
            var random = new Random(rng);
            var mutator = scheme.Mutator(settings);
            var parent = new ParentGraph(0, seed, () => new GraphFingerprint(seed), scheme.KeepsRanges ? ConstantGenes.None() : null);
            for (int attempt = 0; attempt < Tries; attempt++)
            {
                // Parentless, so the mutator applies what it is told (a child of parents would get its own count).
                var copy = Offspring.CloneOf(parent, random);
                var target = new Offspring(copy.Graph, Array.Empty<int>(), Array.Empty<string>(), copy.Genes);
                string print = GraphFingerprint.Of(target.Graph);
                int applied = 0;
                // A graph with little to change gets a bounded number of draws, as the mutator's own attempts are.
                for (int draw = 0; draw < 4 * edits && applied < edits; draw++)
                {
                    var strength = Strengths[random.Next(Strengths.Length)];
                    mutator.Mutate(target, 1, strength, random, BlockLocks.None);
                    string after = GraphFingerprint.Of(target.Graph);
                    if (after == print) continue;
                    print = after;
                    applied++;
                }
                if (applied == edits && validator.IsValid(target.Graph)) return (target.Graph, target.Operations);
            }
            return null;
        }
    }
}
