#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A readable summary of a graph document, for people (the CLI's <c>info</c>).</summary>
    public static class GraphSummary
    {
        /// <summary>Describes format, version hints, targets, lit or unlit, nodes by type, inputs, blocks and diagnostics.</summary>
        public static string Describe(GraphDocument document)
        {
            var text = new StringBuilder();
            text.Append("file: ").AppendLine(document.FilePath);
            text.Append("format: ").AppendLine(document.Format == DocumentFormat.MultiJson
                ? "multi-JSON (Shader Graph 10 or newer)"
                : "legacy single JSON (Shader Graph 8 or older)");
            text.Append("kind: ").AppendLine(document.IsSubGraph ? "sub-graph" : "shader graph");
            text.Append("version hints: ").AppendLine(string.Join("; ", VersionHints(document)));
            if (document.Format == DocumentFormat.MultiJson && !document.IsSubGraph)
            {
                if (document.Targets.Count == 0) text.AppendLine("targets: none");
                foreach (var target in document.Targets)
                    text.Append("target: ").Append(target.ShortTypeName).Append(" (").Append(RenderPipelineNames.Display(target.Pipeline)).Append(")")
                        .Append(target.SubTarget != null ? ", sub-target " + target.SubTarget.ShortTypeName : "")
                        .Append(", ").AppendLine(ShadingName(target.Shading));
            }
            if (document.MasterNode != null)
                text.Append("master node: ").Append(document.MasterNode.ShortTypeName).Append(" (").Append(RenderPipelineNames.Display(LegacyPipeline(document.MasterNode))).AppendLine(")");
            if (!document.IsSubGraph) text.Append("shading: ").AppendLine(ShadingName(document.Shading));

            var regular = document.Nodes.Where(n => n.Kind != NodeKind.Block).ToList();
            text.Append("nodes: ").Append(regular.Count).Append(document.Nodes.Count != regular.Count ? $" (and {document.Nodes.Count - regular.Count} blocks)" : "").AppendLine();
            foreach (var group in regular.GroupBy(n => n.ShortTypeName).OrderByDescending(g => g.Count()).ThenBy(g => g.Key, StringComparer.Ordinal))
                text.Append("  ").Append(group.Count().ToString().PadLeft(4)).Append(' ').AppendLine(group.Key);
            text.Append("edges: ").Append(document.Edges.Count).AppendLine();
            AppendInputs(text, "properties", document.Properties);
            AppendInputs(text, "keywords", document.Keywords);
            if (document.Dropdowns.Count > 0) AppendInputs(text, "dropdowns", document.Dropdowns);

            var blocks = document.OutputBlocks;
            if (blocks.Count > 0)
            {
                text.Append("blocks: ").Append(blocks.Count(b => Connected(document, b))).Append(" of ").Append(blocks.Count).AppendLine(" connected");
                foreach (var block in blocks)
                    text.Append("  ").Append(block.Stage == ShaderStage.Vertex ? "vertex   " : "fragment ").Append(block.ShortName)
                        .AppendLine(Connected(document, block) ? "  <- connected" : "");
            }
            if (document.Groups.Count > 0 || document.StickyNotes.Count > 0)
                text.Append("groups: ").Append(document.Groups.Count).Append(", sticky notes: ").Append(document.StickyNotes.Count).AppendLine();
            if (document.UnownedObjects.Count > 0)
                text.Append("objects no list owns (kept as they are): ").Append(document.UnownedObjects.Count).AppendLine();
            foreach (var diagnostic in document.Diagnostics) text.Append(diagnostic).AppendLine();
            return text.ToString();
        }

        private static bool Connected(GraphDocument document, OutputBlock block) => document.EdgeInto(block.Slot.Reference) != null;

        private static void AppendInputs(StringBuilder text, string title, IReadOnlyList<ShaderInput> inputs)
        {
            text.Append(title).Append(": ").Append(inputs.Count).AppendLine();
            foreach (var input in inputs)
            {
                text.Append("  ").Append(input.DisplayName).Append(" (").Append(input.ShortTypeName);
                if (input.ReferenceName.Length > 0) text.Append(", ").Append(input.ReferenceName);
                text.Append(')');
                if (input.Value is JsonNode value && value.Kind != JsonKind.Object && value.Kind != JsonKind.Array)
                    text.Append(" = ").Append(value is JsonString s ? s.Value : value.ToString());
                text.AppendLine();
            }
        }

        private static IEnumerable<string> VersionHints(GraphDocument document)
        {
            var root = document.Root.Json;
            if (document.Format == DocumentFormat.Legacy)
            {
                if (root["m_SerializedKeywords"] != null) yield return "has keywords list (Shader Graph 7 or 8, Unity 2019.3-2020.1)";
                else if (root["m_ActiveOutputNodeGuidSerialized"] != null) yield return "active output node field (Shader Graph 5 or 6, Unity 2019.1-2019.2)";
                else yield return "no active output node field (Shader Graph 4 or older, Unity 2018)";
                if (document.Nodes.SelectMany(n => n.Slots).Any(s => s.Json["m_ShaderStage"] != null)) yield return "slots use m_ShaderStage (2018 era)";
                yield break;
            }
            var version = root["m_SGVersion"] as JsonNumber;
            if (version == null) yield return "GraphData has no m_SGVersion (Shader Graph 10 preview)";
            else if (version.Lexeme == "2") yield return "GraphData version 2 (Shader Graph 10 or 11)";
            else yield return $"GraphData version {version.Lexeme} (Shader Graph 12 or newer)";
            var firstNode = document.Nodes.FirstOrDefault(n => n.Kind != NodeKind.Block)?.Json ?? document.Nodes.FirstOrDefault()?.Json;
            if (firstNode != null)
            {
                if (firstNode["m_DismissedVersion"] != null) yield return "nodes have m_DismissedVersion (Shader Graph 14 or newer, Unity 2022.2+)";
                else if (firstNode["synonyms"] != null) yield return "nodes have synonyms (Shader Graph 11 to 13)";
                else yield return "nodes have no synonyms (Shader Graph 10)";
            }
            if (root["m_SubDatas"] != null) yield return "GraphData has m_SubDatas (Shader Graph 17, Unity 6)";
        }

        private static RenderPipeline LegacyPipeline(GraphNode master)
        {
            string name = master.ShortTypeName;
            if (name.StartsWith("HD", StringComparison.Ordinal) || name.StartsWith("StackLit", StringComparison.Ordinal)
                || name.StartsWith("Fabric", StringComparison.Ordinal) || name.StartsWith("Hair", StringComparison.Ordinal)
                || name.StartsWith("Eye", StringComparison.Ordinal) || master.TypeName.IndexOf("HighDefinition", StringComparison.Ordinal) >= 0)
                return RenderPipeline.HighDefinition;
            if (name.StartsWith("Sprite", StringComparison.Ordinal) || master.TypeName.IndexOf("Universal", StringComparison.Ordinal) >= 0)
                return RenderPipeline.Universal;
            if (name.StartsWith("Vfx", StringComparison.Ordinal)) return RenderPipeline.VisualEffect;
            return RenderPipeline.Unknown;
        }

        private static string ShadingName(ShadingModel shading) => shading switch
        {
            ShadingModel.Lit => "lit",
            ShadingModel.Unlit => "unlit",
            _ => "neither lit nor unlit",
        };
    }
}
