#nullable enable
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// A chain that contains a fragment-only slot (derivatives, texture samples, shapes) never reaches
    /// a vertex block, and a vertex-only chain never reaches a fragment block.
    /// </summary>
    public sealed class StageRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            // One walk per stage over what all its blocks share (nearly always no conflict); block by block only to say where one is.
            var blocks = context.Document.OutputBlocks;
            bool vertexClean = FindConflict(context, blocks.Where(b => b.Stage == ShaderStage.Vertex).Select(b => b.Slot), StageCapability.Vertex) == null;
            bool fragmentClean = FindConflict(context, blocks.Where(b => b.Stage != ShaderStage.Vertex).Select(b => b.Slot), StageCapability.Fragment) == null;
            if (vertexClean && fragmentClean) return;
            foreach (var block in blocks)
            {
                var need = block.Stage == ShaderStage.Vertex ? StageCapability.Vertex : StageCapability.Fragment;
                var conflict = FindConflict(context, new[] { block.Slot }, need);
                if (conflict != null)
                    problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, conflict.Node.Id,
                        $"{conflict} works only in the {(need == StageCapability.Vertex ? "fragment" : "vertex")} stage, but its chain feeds the {block.Stage.ToString().ToLowerInvariant()} block {block.Name}"));
            }
        }

        /// <summary>The first slot upstream of <paramref name="starts"/> that cannot run in <paramref name="need"/>, or null.</summary>
        private static GraphSlot? FindConflict(ValidationContext context, IEnumerable<GraphSlot> starts, StageCapability need)
        {
            foreach (var slot in context.SlotsUpstreamOf(starts))
                if (slot.Stage != StageCapability.None && (slot.Stage & need) == 0) return slot;
            return null;
        }
    }
}
