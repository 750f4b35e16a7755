#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>The seven mutations ShaderEvo uses, with graph expansion on at a given probability or off.</summary>
    public static class StandardMutations
    {
        /// <summary>
        /// Change preset, perturb constant, replace node, animate, shrink, swap noise map, and expand
        /// when <paramref name="expansionProbability"/> is above 0 (the chance that a drawn expansion applies).
        /// </summary>
        public static IReadOnlyList<IMutation> Create(NodeCatalog catalog, double expansionProbability)
        {
            var mutations = new List<IMutation>
            {
                new ChangePresetMutation(), new PerturbConstantMutation(), new ReplaceNodeMutation(),
                new AnimateMutation(), new ShrinkMutation(), new SwapNoiseMutation(),
            };
            if (expansionProbability > 0) mutations.Add(new ExpandMutation(new SubtreeGrower(catalog), expansionProbability));
            return mutations;
        }
    }
}
