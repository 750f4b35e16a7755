#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Moves a constant a little within its range: an unconnected input's value, a block's own value,
    /// a Color node's color, or the default of a property the subtree reads (a slider keeps to its range). Colors stay in [0, 1] (HDR in [0, 4]); the [0, 1] blocks (Smoothness,
    /// Metallic, Occlusion, Alpha, Alpha Clip) stay there; other values in ±max(1, 2|v|) of where they
    /// started. The step is normal, its deviation a fraction of the range set by the strength.
    /// </summary>
    public sealed class PerturbConstantMutation : IMutation
    {
        private static readonly HashSet<string> UnitBlocks = new HashSet<string>(StringComparer.Ordinal)
        {
            "SurfaceDescription.Smoothness", "SurfaceDescription.Metallic", "SurfaceDescription.Occlusion",
            "SurfaceDescription.Alpha", "SurfaceDescription.AlphaClipThreshold",
        };

        /// <inheritdoc />
        public string Name => "perturb constant";

        /// <inheritdoc />
        public string? Apply(MutationContext context)
        {
            var candidates = new List<(JsonObject Owner, string Key, string What, double Low, double High, bool Relative)>();
            foreach (var block in context.TouchableBlocks)
            {
                if (context.Genome.IsFed(block.Slot) || GraphEdits.IsBound(block.Slot)) continue;
                bool unit = UnitBlocks.Contains(block.Name);
                AddIfNumeric(candidates, block.Slot.Json, "m_Value", $"block {block.Name}", block.Slot, unit);
            }
            foreach (var node in context.TouchableNodes)
            {
                foreach (var slot in node.Slots)
                    if (slot.Direction == SlotDirection.Input && !slot.Hidden && !context.Genome.IsFed(slot) && !GraphEdits.IsBound(slot))
                        AddIfNumeric(candidates, slot.Json, "m_Value", $"{node.ShortTypeName} {node.Id} {slot.DisplayName}", slot, false);
                if (node.ShortTypeName == "ColorNode" && node.GetSetting("m_Color") is JsonObject color && color["color"] is JsonObject)
                {
                    bool hdr = (color["mode"] as JsonNumber)?.Lexeme == "1";
                    candidates.Add((color, "color", $"Color {node.Id}", 0, hdr ? 4 : 1, false));
                }
            }
            // Property defaults read by the touchable subtrees: sliders keep to their range.
            foreach (var node in context.TouchableNodes)
            {
                if (node.Kind != NodeKind.Property || context.Document.FindInput(node.PropertyId ?? "") is not ShaderInput property) continue;
                if (property.Value is JsonNumber && property.Json["m_RangeValues"] is JsonObject range && (property.Json["m_FloatType"] as JsonNumber)?.Lexeme == "1"
                    && range["x"] is JsonNumber rangeLow && range["y"] is JsonNumber rangeHigh)
                    candidates.Add((property.Json, "m_Value", $"property {property.DisplayName}", rangeLow.ToSingle(), rangeHigh.ToSingle(), false));
                else if (property.Value is JsonNumber)
                    candidates.Add((property.Json, "m_Value", $"property {property.DisplayName}", 0, 0, true));
                else if (property.ShortTypeName == "ColorShaderProperty" && property.Value is JsonObject)
                    candidates.Add((property.Json, "m_Value", $"property {property.DisplayName}", 0, (property.Json["m_ColorMode"] as JsonNumber)?.Lexeme == "1" ? 4 : 1, false));
            }
            if (candidates.Count == 0) return null;
            var (owner, key, what, low, high, relative) = candidates[context.Random.Next(candidates.Count)];
            var value = owner[key]!;
            string before = Describe(value);
            owner.Set(key, Perturb(value, low, high, relative, StrengthPolicy.StepFraction(context.Strength), context.Random));
            return $"{Name}: {what} {before} -> {Describe(owner[key]!)}";
        }

        private static void AddIfNumeric(List<(JsonObject, string, string, double, double, bool)> candidates, JsonObject owner, string key, string what, GraphSlot slot, bool unit)
        {
            var value = owner[key];
            if (value == null || !IsNumeric(value)) return;
            string type = slot.ShortTypeName;
            bool color = type.StartsWith("ColorRGB", StringComparison.Ordinal);
            bool hdr = color && (slot.Json["m_ColorMode"] as JsonNumber)?.Lexeme == "1";
            if (unit || color) candidates.Add((owner, key, what, 0, hdr ? 4 : 1, false));
            else candidates.Add((owner, key, what, 0, 0, true));
        }

        private static bool IsNumeric(JsonNode value) =>
            value is JsonNumber || (value is JsonObject obj && obj.Count > 0 && obj.Count <= 4 && obj.Members.All(m => m.Value is JsonNumber));

        private static JsonNode Perturb(JsonNode value, double low, double high, bool relative, double fraction, Random random)
        {
            if (value is JsonNumber number) return JsonNumber.FromFloat(Step(number.ToSingle(), low, high, relative, fraction, random));
            var result = new JsonObject();
            foreach (var member in ((JsonObject)value).Members)
            {
                // Alpha of a color stays as it is; the visible channels move.
                float component = ((JsonNumber)member.Value).ToSingle();
                result.Set(member.Key, member.Key == "a" ? JsonNumber.FromFloat(component) : JsonNumber.FromFloat(Step(component, low, high, relative, fraction, random)));
            }
            return result;
        }

        private static float Step(float value, double low, double high, bool relative, double fraction, Random random)
        {
            if (relative)
            {
                double reach = Math.Max(1.0, 2 * Math.Abs(value));
                low = value - reach;
                high = value + reach;
            }
            double sigma = fraction * (high - low);
            // Box-Muller from the one seeded generator.
            double u1 = 1.0 - random.NextDouble(), u2 = random.NextDouble();
            double gaussian = Math.Sqrt(-2.0 * Math.Log(u1)) * Math.Cos(2 * Math.PI * u2);
            double moved = Math.Min(high, Math.Max(low, value + gaussian * sigma));
            float result = (float)Math.Round(moved, 4);
            if (result == value) result = (float)Math.Min(high, Math.Max(low, value + (value + sigma <= high ? sigma : -sigma)));
            return result;
        }

        private static string Describe(JsonNode value) => value is JsonNumber number
            ? number.ToSingle().ToString("0.####", CultureInfo.InvariantCulture)
            : "(" + string.Join(", ", ((JsonObject)value).Members.Select(m => ((JsonNumber)m.Value).ToSingle().ToString("0.####", CultureInfo.InvariantCulture))) + ")";
    }
}
