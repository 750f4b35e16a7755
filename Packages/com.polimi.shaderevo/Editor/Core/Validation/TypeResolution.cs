#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Resolves the type a dynamic output carries, the way Shader Graph concretizes nodes: a
    /// dynamic-value output (Multiply) is a matrix when its connected dynamic inputs all bring
    /// matrices (matrix times vector is a vector); dynamic-vector and dynamic-matrix outputs stay
    /// vector and matrix.
    /// </summary>
    internal static class TypeResolution
    {
        public static SlotValueType OutputType(ValidationContext context, GraphSlot output) =>
            OutputType(context, output, new HashSet<string>());

        private static SlotValueType OutputType(ValidationContext context, GraphSlot output, HashSet<string> visiting)
        {
            var declared = SlotTypes.ValueTypeOf(output.TypeName);
            if (declared != SlotValueType.Dynamic) return declared;
            if (!visiting.Add(output.Node.Id)) return SlotValueType.DynamicVector; // a cycle; CycleRule reports it
            try
            {
                bool matrix = false;
                foreach (var edge in context.EdgesIntoNode(output.Node.Id))
                {
                    var input = output.Node.FindSlot(edge.Input.SlotId);
                    if (input == null || SlotTypes.ValueTypeOf(input.TypeName) != SlotValueType.Dynamic) continue;
                    var source = context.Document.FindSlot(edge.Output);
                    if (source == null) continue;
                    if (!SlotTypes.IsMatrix(OutputType(context, source, visiting))) return SlotValueType.DynamicVector;
                    matrix = true;
                }
                return matrix ? SlotValueType.DynamicMatrix : SlotValueType.DynamicVector;
            }
            finally
            {
                // Only the current path counts as a cycle: a node reached twice along two branches is fine.
                visiting.Remove(output.Node.Id);
            }
        }
    }
}
