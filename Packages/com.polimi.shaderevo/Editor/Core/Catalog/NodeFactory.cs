#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>Creates nodes from catalog entries, with exactly the members, order, versions and slots Unity writes.</summary>
    public static class NodeFactory
    {
        /// <summary>What <paramref name="definition"/> describes, as a spec for <see cref="GraphDocument.AddNode"/>.</summary>
        public static NodeSpec Spec(NodeDefinition definition, float x, float y)
        {
            if (definition == null) throw new ArgumentNullException(nameof(definition));
            var spec = new NodeSpec(definition.TypeName, definition.Title)
            {
                SgVersion = definition.Version,
                X = x,
                Y = y,
                Precision = definition.Precision,
                PreviewExpanded = definition.PreviewExpanded,
                PreviewMode = definition.PreviewMode,
            };
            spec.Synonyms.AddRange(definition.Synonyms);
            spec.Slots.AddRange(SlotSpecs(definition.Slots));
            foreach (var field in definition.Fields.Members) spec.Settings.Add(new KeyValuePair<string, JsonNode>(field.Key, Fresh(field.Value)));
            return spec;
        }

        /// <summary>Specs of fresh slots as the catalog describes them.</summary>
        public static List<SlotSpec> SlotSpecs(IReadOnlyList<SlotDefinition> slots)
        {
            var specs = new List<SlotSpec>();
            foreach (var slot in slots)
            {
                var spec = new SlotSpec(slot.TypeName, slot.Id, slot.Name, slot.Direction, slot.ShaderName, slot.Stage) { Hidden = slot.Hidden };
                foreach (var field in slot.Fields.Members) spec.Fields.Add(new KeyValuePair<string, JsonNode>(field.Key, Fresh(field.Value)));
                specs.Add(spec);
            }
            return specs;
        }

        /// <summary>
        /// Rebuilds the slots of every catalog-type node of <paramref name="document"/> from the
        /// catalog, as Unity does from the nodes' code when it loads a graph: after this, slots have
        /// the ids, classes, names and defaults of the current Shader Graph.
        /// </summary>
        public static void RebuildSlots(GraphDocument document, NodeCatalog catalog)
        {
            foreach (var node in new List<GraphNode>(document.Nodes))
            {
                var definition = catalog.Find(node.TypeName);
                if (definition != null) document.SetSlots(node, SlotSpecs(definition.SlotsFor(node.Json)));
            }
        }

        /// <summary>
        /// Adds a node of <paramref name="definition"/> at (<paramref name="x"/>, <paramref name="y"/>) to
        /// <paramref name="document"/>, shaped as the document's version writes nodes and slots
        /// (<see cref="DocumentShape"/>): the catalog's are Shader Graph 14's.
        /// </summary>
        public static GraphNode Create(GraphDocument document, NodeDefinition definition, float x, float y)
        {
            var node = document.AddNode(Spec(definition, x, y));
            DocumentShape.Of(document, node).Conform(node);
            return node;
        }

        /// <summary>
        /// Rebuilds <paramref name="node"/>'s slots from <paramref name="definition"/> for its current
        /// settings (<see cref="GraphDocument.SetSlots"/>), new slots shaped as the document's others.
        /// </summary>
        public static void RebuildSlots(GraphDocument document, GraphNode node, NodeDefinition definition)
        {
            document.SetSlots(node, SlotSpecs(definition.SlotsFor(node.Json)));
            DocumentShape.Of(document, node).Conform(node);
        }

        /// <summary>
        /// A detached copy printed as Unity prints values: catalog numbers are written for people
        /// (0.5, 2.0), so floats are re-printed through the float formatter.
        /// </summary>
        internal static JsonNode Fresh(JsonNode value)
        {
            switch (value)
            {
                case JsonObject obj:
                    var copy = new JsonObject();
                    foreach (var member in obj.Members) copy.Set(member.Key, Fresh(member.Value));
                    return copy;
                case JsonArray array:
                    var items = new JsonArray();
                    foreach (var item in array.Items) items.Add(Fresh(item));
                    return items;
                case JsonNumber number when !number.IsInteger:
                    return JsonNumber.FromFloat(number.ToSingle());
                case JsonNumber number:
                    return JsonNumber.FromInteger(number.TryToInt64(out long whole) ? whole : 0);
                case JsonString text:
                    return new JsonString(text.Value);
                case JsonLiteral literal:
                    return literal.Kind == JsonKind.Null ? JsonLiteral.Null() : JsonLiteral.FromBoolean(literal.Kind == JsonKind.True);
                default:
                    throw new InvalidOperationException("unknown JSON node");
            }
        }
    }
}
