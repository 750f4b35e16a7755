#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Every block node sits in the context of its stage. A connected block that belongs to no active
    /// target's pipeline (an HDRP block in a URP graph) is an error; one the pipeline has but the
    /// active sub-target does not use (Metallic in an unlit graph) is inactive, a warning: Unity keeps
    /// such blocks when a graph is switched between lit and unlit.
    /// </summary>
    public sealed class BlockTargetRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            var document = context.Document;
            foreach (var block in document.OutputBlocks)
            {
                if (block.Node.Kind != NodeKind.Block) continue;
                bool vertexName = block.Name.StartsWith("VertexDescription.", System.StringComparison.Ordinal);
                if (vertexName != (block.Stage == ShaderStage.Vertex))
                    problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, block.Node.Id, $"the block {block.Name} is in the {block.Stage.ToString().ToLowerInvariant()} context"));
                if (context.EdgesInto(block.Slot.Reference).Count == 0) continue;
                if (BlockDescriptors.IsForeign(document, block.Name))
                    problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, block.Node.Id,
                        $"the block {block.Name} is connected, but it is not a block of the graph's targets ({TargetNames(document)})"));
                else if (BlockDescriptors.IsUsed(document, block.Name) == false)
                    problems.Add(new GraphDiagnostic(DiagnosticSeverity.Warning, block.Node.Id,
                        $"the block {block.Name} is connected, but the active targets ({TargetNames(document)}) do not use it, so its input is ignored"));
            }
        }

        private static string TargetNames(GraphDocument document)
        {
            var names = new List<string>();
            foreach (var target in document.Targets) names.Add(target.SubTarget?.ShortTypeName ?? target.ShortTypeName);
            return string.Join(", ", names);
        }
    }
}
