#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Nodes of catalog types have the slots the node's code creates: same ids, classes and
    /// directions. On load Unity rebuilds slots from code, adding missing ones, retyping wrong ones
    /// and deleting unknown ones with their edges. In a Shader Graph 14 era file (nodes carry
    /// <c>m_DismissedVersion</c>) a difference is an error; in older files it is what Unity's
    /// upgrade will change, so a warning, unless an edge uses a slot the code does not have. A slot the
    /// code does not create (one a vendor's or a newer build adds to a stock node) is a warning in
    /// every file while nothing is connected to it: Unity's load removes it and nothing changes.
    /// </summary>
    public sealed class CatalogSlotRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            var document = context.Document;
            foreach (var node in document.Nodes)
            {
                var definition = context.Catalog.Find(node.TypeName);
                if (definition == null) continue;
                bool current = document.Format == DocumentFormat.MultiJson && node.Json["m_DismissedVersion"] != null;
                var severity = current ? DiagnosticSeverity.Error : DiagnosticSeverity.Warning;
                var slots = definition.SlotsFor(node.Json);
                foreach (var expected in slots)
                {
                    var slot = node.FindSlot(expected.Id);
                    if (slot == null)
                    {
                        problems.Add(new GraphDiagnostic(severity, node.Id, $"the {definition.Title} node has no slot {expected.Name} ({expected.Id})"));
                        continue;
                    }
                    if (slot.Direction != expected.Direction)
                        problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, node.Id, $"slot {slot.SlotId} of the {definition.Title} node is an {Word(slot.Direction)}, expected an {Word(expected.Direction)}"));
                    else if (!expected.Allows(slot.TypeName))
                        problems.Add(new GraphDiagnostic(severity, node.Id, $"slot {expected.Name} ({expected.Id}) of the {definition.Title} node is a {Short(slot.TypeName)}, expected a {Short(expected.TypeName)}"));
                }
                foreach (var slot in node.Slots)
                {
                    if (Find(slots, slot.SlotId) != null) continue;
                    bool used = document.EdgeInto(slot.Reference) != null || document.EdgesFrom(slot.Reference).Count > 0;
                    problems.Add(new GraphDiagnostic(used ? DiagnosticSeverity.Error : DiagnosticSeverity.Warning, node.Id,
                        $"the {definition.Title} node has a slot {slot.DisplayName} ({slot.SlotId}) its code does not create" + (used ? "; Unity deletes it and its edges" : "; Unity removes it on load")));
                }
            }
        }

        private static SlotDefinition? Find(IReadOnlyList<SlotDefinition> slots, int id)
        {
            foreach (var slot in slots)
                if (slot.Id == id) return slot;
            return null;
        }

        private static string Word(SlotDirection direction) => direction == SlotDirection.Input ? "input" : "output";

        private static string Short(string typeName) => typeName.Substring(typeName.LastIndexOf('.') + 1);
    }
}
