#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Upgrade
{
    /// <summary>
    /// A block field descriptor a legacy master slot maps to: the block node and slot Unity's
    /// <c>BlockNode.Init</c> makes for it (the slot class follows the descriptor's control), and how
    /// the master slot's value is copied over (<c>CopyValuesFrom</c> of the new slot's class).
    /// </summary>
    internal sealed class UpgradeBlock
    {
        /// <summary>The slot a descriptor's control makes, as far as the upgrade writes it differently.</summary>
        internal enum SlotKind { Float, Vector2, Vector3, Space, ColorRgb, ColorRgba, DiffusionProfile }

        private const string ShaderGraphNamespace = "UnityEditor.ShaderGraph.";

        private static readonly HashSet<string> SpaceSlotTypes = new HashSet<string>(StringComparer.Ordinal)
        {
            "PositionMaterialSlot", "NormalMaterialSlot", "TangentMaterialSlot", "BitangentMaterialSlot", "ViewDirectionMaterialSlot",
        };

        // Vector3MaterialSlot.CopyValuesFrom takes any slot of that family (HDRP's DefaultMaterialSlot is one).
        private static readonly HashSet<string> Vector3SlotTypes = new HashSet<string>(SpaceSlotTypes, StringComparer.Ordinal)
        {
            "Vector3MaterialSlot", "ColorRGBMaterialSlot", "DefaultMaterialSlot",
        };

        private static readonly HashSet<string> Vector4SlotTypes = new HashSet<string>(StringComparer.Ordinal)
        {
            "Vector4MaterialSlot", "ColorRGBAMaterialSlot", "ScreenPositionMaterialSlot", "VertexColorMaterialSlot",
        };

        // The fragment normals whose space Unity's upgrade resets to the descriptor's (a stale master space bug).
        private static readonly HashSet<string> FixedSpaceNormals = new HashSet<string>(StringComparer.Ordinal)
        {
            "SurfaceDescription.NormalTS", "SurfaceDescription.NormalOS", "SurfaceDescription.NormalWS",
        };

        public UpgradeBlock(string name, string displayName, bool vertex, SlotKind kind, string slotType, float r, float g = 0, float b = 0, float a = 1, int space = 0, bool hdr = false)
        {
            Name = name;
            DisplayName = displayName;
            Vertex = vertex;
            Kind = kind;
            // HDRP's own slot classes are given with their namespace.
            SlotType = slotType.IndexOf('.') >= 0 ? slotType : ShaderGraphNamespace + slotType;
            R = r;
            G = g;
            B = b;
            A = a;
            Space = space;
            Hdr = hdr;
        }

        /// <summary><c>tag.name</c>, e.g. <c>SurfaceDescription.BaseColor</c>.</summary>
        public string Name { get; }

        public string ShaderOutputName => Name.Substring(Name.IndexOf('.') + 1);

        public string DisplayName { get; }

        public bool Vertex { get; }

        public SlotKind Kind { get; }

        public string SlotType { get; }

        public float R { get; }

        public float G { get; }

        public float B { get; }

        public float A { get; }

        public int Space { get; }

        public bool Hdr { get; }

        /// <summary>The block's slot, with the master slot's value copied over as Unity's <c>CopyValuesFrom</c> does.</summary>
        public JsonObject CreateSlot(string slotId, GraphSlot? masterSlot)
        {
            string masterType = masterSlot == null ? "" : ShortName(LegacyUpgrader.CurrentTypeName(masterSlot.TypeName));
            var master = masterSlot?.Json;
            var result = MultiJsonObjects.Header(SlotType, slotId, 0)
                .Set("m_Id", JsonNumber.FromInteger(0))
                .Set("m_DisplayName", new JsonString(DisplayName))
                .Set("m_SlotType", JsonNumber.FromInteger(0))
                .Set("m_Hidden", JsonLiteral.FromBoolean(false))
                .Set("m_ShaderOutputName", new JsonString(ShaderOutputName))
                .Set("m_StageCapability", JsonNumber.FromInteger(Vertex ? 1 : 2));
            JsonNode? copied = null;
            switch (Kind)
            {
                case SlotKind.Float:
                    if (master != null && masterType == "Vector1MaterialSlot" && master["m_Value"] is JsonNumber number) copied = number.Clone();
                    result.Set("m_Value", copied ?? JsonNumber.FromFloat(R));
                    result.Set("m_DefaultValue", JsonNumber.FromFloat(R));
                    result.Set("m_Labels", new JsonArray());
                    break;
                case SlotKind.DiffusionProfile:
                    // Its CopyValuesFrom takes only the profile asset of another diffusion-profile slot, not the float.
                    result.Set("m_Value", JsonNumber.FromFloat(0f));
                    result.Set("m_DefaultValue", JsonNumber.FromFloat(0f));
                    result.Set("m_Labels", new JsonArray());
                    result.Set("m_DiffusionProfile", new JsonObject().Set("selectedEntry", JsonNumber.FromInteger(0)).Set("popupEntries", new JsonArray()));
                    result.Set("m_SerializedDiffusionProfile", master != null && masterType == "DiffusionProfileInputMaterialSlot" && master["m_SerializedDiffusionProfile"] is JsonString profile
                        ? profile.Clone() : new JsonString(""));
                    // A new slot starts at version 0; HDRP moves it to 1 the first time it generates the shader.
                    result.Set("m_Version", JsonNumber.FromInteger(0));
                    break;
                case SlotKind.Vector2:
                    if (master != null && masterType == "Vector2MaterialSlot" && master["m_Value"] is JsonObject vector2) copied = vector2.Clone();
                    result.Set("m_Value", copied ?? new JsonObject().Set("x", JsonNumber.FromFloat(R)).Set("y", JsonNumber.FromFloat(G)));
                    result.Set("m_DefaultValue", LegacyUpgrader.VectorValue(2, 0f));
                    result.Set("m_Labels", new JsonArray());
                    break;
                case SlotKind.Vector3:
                    if (master != null && Vector3SlotTypes.Contains(masterType) && master["m_Value"] is JsonObject vector3) copied = vector3.Clone();
                    result.Set("m_Value", copied ?? new JsonObject()
                        .Set("x", JsonNumber.FromFloat(R)).Set("y", JsonNumber.FromFloat(G)).Set("z", JsonNumber.FromFloat(B)));
                    result.Set("m_DefaultValue", LegacyUpgrader.VectorValue(3, 0f));
                    result.Set("m_Labels", new JsonArray());
                    break;
                case SlotKind.Space:
                    result.Set("m_Value", LegacyUpgrader.VectorValue(3, 0f));
                    result.Set("m_DefaultValue", LegacyUpgrader.VectorValue(3, 0f));
                    result.Set("m_Labels", new JsonArray());
                    JsonNode space = JsonNumber.FromInteger(Space);
                    if (!FixedSpaceNormals.Contains(Name) && master != null && SpaceSlotTypes.Contains(masterType))
                        space = master["m_Space"] is JsonNumber masterSpace ? masterSpace.Clone() : JsonNumber.FromInteger(2);
                    result.Set("m_Space", space);
                    break;
                case SlotKind.ColorRgb:
                    if (master != null && Vector3SlotTypes.Contains(masterType) && master["m_Value"] is JsonObject color) copied = color.Clone();
                    result.Set("m_Value", copied ?? new JsonObject()
                        .Set("x", JsonNumber.FromFloat(R)).Set("y", JsonNumber.FromFloat(G)).Set("z", JsonNumber.FromFloat(B)));
                    result.Set("m_DefaultValue", LegacyUpgrader.VectorValue(3, 0f));
                    result.Set("m_Labels", new JsonArray());
                    result.Set("m_ColorMode", JsonNumber.FromInteger(Hdr ? 1 : 0));
                    result.Set("m_DefaultColor", LegacyUpgrader.ColorValue(R, G, B, A));
                    break;
                default:
                    if (master != null && Vector4SlotTypes.Contains(masterType) && master["m_Value"] is JsonObject vector4) copied = vector4.Clone();
                    result.Set("m_Value", copied ?? new JsonObject()
                        .Set("x", JsonNumber.FromFloat(R)).Set("y", JsonNumber.FromFloat(G))
                        .Set("z", JsonNumber.FromFloat(B)).Set("w", JsonNumber.FromFloat(A)));
                    result.Set("m_DefaultValue", LegacyUpgrader.VectorValue(4, 0f));
                    result.Set("m_Labels", new JsonArray());
                    break;
            }
            return result;
        }

        private static string ShortName(string type) => type.Substring(type.LastIndexOf('.') + 1);
    }
}
