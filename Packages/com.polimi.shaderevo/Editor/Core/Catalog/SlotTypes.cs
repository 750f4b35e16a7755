#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Catalog
{
    /// <summary>
    /// What each Shader Graph slot class carries, and which outputs an input accepts, as Unity's
    /// <c>SlotValueHelper.AreCompatible</c> decides (read in Shader Graph 14.0.10): vectors, floats
    /// and booleans convert into each other; a matrix feeds matrices no larger than itself; textures,
    /// samplers, gradients and virtual textures only feed their own kind.
    /// </summary>
    public static class SlotTypes
    {
        /// <summary>The value type of slot class <paramref name="slotTypeName"/> (full or short name).</summary>
        public static SlotValueType ValueTypeOf(string slotTypeName)
        {
            string name = slotTypeName.Substring(slotTypeName.LastIndexOf('.') + 1);
            return ByClass.TryGetValue(name, out var type) ? type : SlotValueType.Unknown;
        }

        /// <summary>Whether the type is a scalar, vector or boolean (the types that convert into each other).</summary>
        public static bool IsVectorLike(SlotValueType type) =>
            type == SlotValueType.Vector1 || type == SlotValueType.Vector2 || type == SlotValueType.Vector3
            || type == SlotValueType.Vector4 || type == SlotValueType.Boolean || type == SlotValueType.DynamicVector;

        /// <summary>Whether the type is a matrix (fixed or dynamic).</summary>
        public static bool IsMatrix(SlotValueType type) =>
            type == SlotValueType.Matrix2 || type == SlotValueType.Matrix3 || type == SlotValueType.Matrix4 || type == SlotValueType.DynamicMatrix;

        /// <summary>
        /// Whether an input declared as <paramref name="input"/> accepts an output whose resolved type
        /// is <paramref name="output"/> (an unresolved dynamic output counts as its widest case:
        /// DynamicVector as a vector, DynamicMatrix as Matrix4). Unknown types are not judged: true.
        /// </summary>
        public static bool Accepts(SlotValueType input, SlotValueType output)
        {
            if (input == SlotValueType.Unknown || output == SlotValueType.Unknown) return true;
            if (input == SlotValueType.PropertyConnectionState) return false; // only property outputs; see the validator
            switch (output)
            {
                case SlotValueType.Vector1:
                case SlotValueType.Vector2:
                case SlotValueType.Vector3:
                case SlotValueType.Vector4:
                case SlotValueType.Boolean:
                case SlotValueType.DynamicVector:
                    return input == SlotValueType.Dynamic || IsVectorLike(input);
                case SlotValueType.Matrix2:
                    return input == SlotValueType.Dynamic || input == SlotValueType.DynamicMatrix || input == SlotValueType.Matrix2;
                case SlotValueType.Matrix3:
                    return input == SlotValueType.Dynamic || input == SlotValueType.DynamicMatrix || input == SlotValueType.Matrix2 || input == SlotValueType.Matrix3;
                case SlotValueType.Matrix4:
                case SlotValueType.DynamicMatrix:
                    return input == SlotValueType.Dynamic || IsMatrix(input);
                case SlotValueType.Dynamic:
                    return input == SlotValueType.Dynamic || IsVectorLike(input) || IsMatrix(input);
                default:
                    return input == output;
            }
        }

        private static readonly Dictionary<string, SlotValueType> ByClass = new Dictionary<string, SlotValueType>(StringComparer.Ordinal)
        {
            ["Vector1MaterialSlot"] = SlotValueType.Vector1,
            ["Vector2MaterialSlot"] = SlotValueType.Vector2,
            ["UVMaterialSlot"] = SlotValueType.Vector2,
            ["Vector3MaterialSlot"] = SlotValueType.Vector3,
            ["ColorRGBMaterialSlot"] = SlotValueType.Vector3,
            ["PositionMaterialSlot"] = SlotValueType.Vector3,
            ["NormalMaterialSlot"] = SlotValueType.Vector3,
            ["TangentMaterialSlot"] = SlotValueType.Vector3,
            ["BitangentMaterialSlot"] = SlotValueType.Vector3,
            ["ViewDirectionMaterialSlot"] = SlotValueType.Vector3,
            ["Vector4MaterialSlot"] = SlotValueType.Vector4,
            ["ColorRGBAMaterialSlot"] = SlotValueType.Vector4,
            ["VertexColorMaterialSlot"] = SlotValueType.Vector4,
            ["ScreenPositionMaterialSlot"] = SlotValueType.Vector4,
            ["DynamicVectorMaterialSlot"] = SlotValueType.DynamicVector,
            ["DynamicValueMaterialSlot"] = SlotValueType.Dynamic,
            ["DynamicMatrixMaterialSlot"] = SlotValueType.DynamicMatrix,
            ["Matrix2MaterialSlot"] = SlotValueType.Matrix2,
            ["Matrix3MaterialSlot"] = SlotValueType.Matrix3,
            ["Matrix4MaterialSlot"] = SlotValueType.Matrix4,
            ["BooleanMaterialSlot"] = SlotValueType.Boolean,
            ["Texture2DMaterialSlot"] = SlotValueType.Texture2D,
            ["Texture2DInputMaterialSlot"] = SlotValueType.Texture2D,
            ["Texture2DArrayMaterialSlot"] = SlotValueType.Texture2DArray,
            ["Texture2DArrayInputMaterialSlot"] = SlotValueType.Texture2DArray,
            ["Texture3DMaterialSlot"] = SlotValueType.Texture3D,
            ["Texture3DInputMaterialSlot"] = SlotValueType.Texture3D,
            ["CubemapMaterialSlot"] = SlotValueType.Cubemap,
            ["CubemapInputMaterialSlot"] = SlotValueType.Cubemap,
            ["SamplerStateMaterialSlot"] = SlotValueType.SamplerState,
            ["GradientMaterialSlot"] = SlotValueType.Gradient,
            ["GradientInputMaterialSlot"] = SlotValueType.Gradient,
            ["VirtualTextureMaterialSlot"] = SlotValueType.VirtualTexture,
            ["VirtualTextureInputMaterialSlot"] = SlotValueType.VirtualTexture,
            ["PropertyConnectionStateMaterialSlot"] = SlotValueType.PropertyConnectionState,
        };
    }
}
