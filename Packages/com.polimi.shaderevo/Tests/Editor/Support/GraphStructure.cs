#nullable enable
using System.Linq;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Tests.Support
{
    /// <summary>What a graph is without its constants: what must not change when only constants move.</summary>
    internal static class GraphStructure
    {
        /// <summary>The graph's text with every constant of its genome (<see cref="GenomeView.Leaves"/>) blanked.</summary>
        public static string WithoutConstants(GraphDocument document)
        {
            var copy = document.Copy();
            var genome = new GenomeView(copy);
            foreach (var leaf in genome.Blocks.SelectMany(genome.Leaves)) leaf.Owner.Set(leaf.Key, new JsonString("constant"));
            return copy.ToText();
        }
    }
}
