#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>
    /// New, empty shader graphs as Shader Graph 14 creates them from Create > Shader Graph > URP (or
    /// Built-In) > Lit (or Unlit): the graph, its default category, the target with its sub-target, and
    /// the default blocks of the master stack. (HDRP targets carry data objects not modelled here.)
    /// </summary>
    public static class GraphTemplate
    {
        private const string UniversalNamespace = "UnityEditor.Rendering.Universal.ShaderGraph.";
        private const string BuiltInNamespace = "UnityEditor.Rendering.BuiltIn.ShaderGraph.";

        /// <summary>
        /// A new graph for <paramref name="pipeline"/> (Universal or BuiltIn), lit or unlit, named by
        /// <paramref name="path"/>, with ids from <paramref name="ids"/>.
        /// </summary>
        public static GraphDocument New(RenderPipeline pipeline, bool lit, string path, IIdSource ids)
        {
            if (ids == null) throw new ArgumentNullException(nameof(ids));
            if (pipeline != RenderPipeline.Universal && pipeline != RenderPipeline.BuiltIn)
                throw new ArgumentException($"new graphs can target URP or the Built-in pipeline, not {pipeline}", nameof(pipeline));
            string rootId = ids.NewObjectId(), categoryId = ids.NewObjectId(), targetId = ids.NewObjectId(), subTargetId = ids.NewObjectId();
            var objects = new List<JsonObject>
            {
                MultiJsonObjects.Header("UnityEditor.ShaderGraph.CategoryData", categoryId, 0)
                    .Set("m_Name", new JsonString(""))
                    .Set("m_ChildObjectList", new JsonArray()),
                pipeline == RenderPipeline.Universal ? UniversalTarget(targetId, subTargetId) : BuiltInTarget(targetId, subTargetId),
                SubTarget(pipeline, lit, subTargetId),
            };
            objects.Sort((a, b) => string.CompareOrdinal(((JsonString)a["m_ObjectId"]!).Value, ((JsonString)b["m_ObjectId"]!).Value));
            var root = MultiJsonObjects.Header("UnityEditor.ShaderGraph.GraphData", rootId, SgVersions.Latest("UnityEditor.ShaderGraph.GraphData"))
                .Set("m_Properties", new JsonArray())
                .Set("m_Keywords", new JsonArray())
                .Set("m_Dropdowns", new JsonArray())
                .Set("m_CategoryData", List(categoryId))
                .Set("m_Nodes", new JsonArray())
                .Set("m_GroupDatas", new JsonArray())
                .Set("m_StickyNoteDatas", new JsonArray())
                .Set("m_Edges", new JsonArray())
                .Set("m_VertexContext", Context(0))
                .Set("m_FragmentContext", Context(200))
                .Set("m_PreviewData", new JsonObject()
                    .Set("serializedMesh", new JsonObject()
                        .Set("m_SerializedMesh", new JsonString("{\"mesh\":{\"instanceID\":0}}"))
                        .Set("m_Guid", new JsonString("")))
                    .Set("preventRotation", JsonLiteral.FromBoolean(false)))
                .Set("m_Path", new JsonString("Shader Graphs"))
                .Set("m_GraphPrecision", JsonNumber.FromInteger(1))
                .Set("m_PreviewMode", JsonNumber.FromInteger(2))
                .Set("m_OutputNode", MultiJsonObjects.Reference(""))
                .Set("m_ActiveTargets", List(targetId));
            var text = new StringBuilder();
            foreach (var obj in new[] { root }.Concat(objects)) text.Append(JsonPrinter.Print(obj, 0, "\n")).Append("\n\n");

            var document = GraphDocument.Parse(text.ToString(), path);
            document.Ids = ids;
            foreach (var block in BlockDefinition.VertexBlocks) document.AddNode(block.Spec(0, 0));
            document.AddNode(BlockDefinition.BaseColor.Spec(0, 200));
            if (lit)
                foreach (var block in BlockDefinition.LitFragmentBlocks) document.AddNode(block.Spec(0, 200));
            return GraphDocument.Parse(document.ToText(), path);
        }

        private static JsonObject UniversalTarget(string id, string subTargetId) =>
            MultiJsonObjects.Header(UniversalNamespace + "UniversalTarget", id, SgVersions.Latest(UniversalNamespace + "UniversalTarget"))
                .Set("m_Datas", new JsonArray())
                .Set("m_ActiveSubTarget", MultiJsonObjects.Reference(subTargetId))
                .Set("m_AllowMaterialOverride", JsonLiteral.FromBoolean(false))
                .Set("m_SurfaceType", JsonNumber.FromInteger(0))
                .Set("m_ZTestMode", JsonNumber.FromInteger(4))
                .Set("m_ZWriteControl", JsonNumber.FromInteger(0))
                .Set("m_AlphaMode", JsonNumber.FromInteger(0))
                .Set("m_RenderFace", JsonNumber.FromInteger(2))
                .Set("m_AlphaClip", JsonLiteral.FromBoolean(false))
                .Set("m_CastShadows", JsonLiteral.FromBoolean(true))
                .Set("m_ReceiveShadows", JsonLiteral.FromBoolean(true))
                .Set("m_SupportsLODCrossFade", JsonLiteral.FromBoolean(false))
                .Set("m_CustomEditorGUI", new JsonString(""))
                .Set("m_SupportVFX", JsonLiteral.FromBoolean(false));

        private static JsonObject BuiltInTarget(string id, string subTargetId) =>
            MultiJsonObjects.Header(BuiltInNamespace + "BuiltInTarget", id, SgVersions.Latest(BuiltInNamespace + "BuiltInTarget"))
                .Set("m_ActiveSubTarget", MultiJsonObjects.Reference(subTargetId))
                .Set("m_AllowMaterialOverride", JsonLiteral.FromBoolean(false))
                .Set("m_SurfaceType", JsonNumber.FromInteger(0))
                .Set("m_ZWriteControl", JsonNumber.FromInteger(0))
                .Set("m_ZTestMode", JsonNumber.FromInteger(4))
                .Set("m_AlphaMode", JsonNumber.FromInteger(0))
                .Set("m_RenderFace", JsonNumber.FromInteger(2))
                .Set("m_AlphaClip", JsonLiteral.FromBoolean(false))
                .Set("m_CustomEditorGUI", new JsonString(""));

        private static JsonObject SubTarget(RenderPipeline pipeline, bool lit, string id)
        {
            string type = pipeline == RenderPipeline.Universal
                ? UniversalNamespace + (lit ? "UniversalLitSubTarget" : "UniversalUnlitSubTarget")
                : BuiltInNamespace + (lit ? "BuiltInLitSubTarget" : "BuiltInUnlitSubTarget");
            var json = MultiJsonObjects.Header(type, id, SgVersions.Latest(type));
            if (!lit) return json;
            json.Set("m_WorkflowMode", JsonNumber.FromInteger(1)).Set("m_NormalDropOffSpace", JsonNumber.FromInteger(0));
            if (pipeline == RenderPipeline.Universal)
                json.Set("m_ClearCoat", JsonLiteral.FromBoolean(false)).Set("m_BlendModePreserveSpecular", JsonLiteral.FromBoolean(true));
            return json;
        }

        private static JsonArray List(string id)
        {
            var list = new JsonArray();
            list.Add(MultiJsonObjects.Reference(id));
            return list;
        }

        private static JsonObject Context(float y) => new JsonObject()
            .Set("m_Position", new JsonObject().Set("x", JsonNumber.FromFloat(0)).Set("y", JsonNumber.FromFloat(y)))
            .Set("m_Blocks", new JsonArray());
    }
}
