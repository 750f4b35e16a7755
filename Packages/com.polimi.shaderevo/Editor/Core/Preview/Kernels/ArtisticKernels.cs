#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;
using static Polimi.ShaderEvo.Core.Preview.Kernels.Lanes;

namespace Polimi.ShaderEvo.Core.Preview.Kernels
{
    /// <summary>Artistic nodes (shadergraph-format.md §3.5): blend modes, colour adjustments, masks and normal operations.</summary>
    internal static class ArtisticKernels
    {
        public static void Register(Dictionary<string, Action<KernelContext>> kernels)
        {
            kernels["BlendNode"] = Blend;
            kernels["ContrastNode"] = c =>
            {
                float midpoint = (float)Math.Pow(0.5, 2.2);
                Map(c, 0, 1, 2, (x, contrast) => (x - midpoint) * contrast + midpoint);
            };
            kernels["SaturationNode"] = c => Color3(c, 0, 2, new[] { 1 }, (r, g, b, p, o) =>
            {
                float luma = r * 0.2126729f + g * 0.7151522f + b * 0.0721750f;
                o[0] = luma + p[0] * (r - luma);
                o[1] = luma + p[0] * (g - luma);
                o[2] = luma + p[0] * (b - luma);
            });
            kernels["HueNode"] = c =>
            {
                bool normalized = c.Int("m_HueMode", 0) == 1;
                Color3(c, 0, 2, new[] { 1 }, (r, g, b, p, o) =>
                {
                    ColorMath.RgbToHsv(r, g, b, out float h, out float s, out float v);
                    h += normalized ? p[0] : p[0] / 360f;
                    h = h < 0 ? h + 1 : h > 1 ? h - 1 : h;
                    ColorMath.HsvToRgb(h, s, v, out o[0], out o[1], out o[2]);
                });
            };
            kernels["InvertColorsNode"] = c =>
            {
                var flags = new float[] { c.Bool("m_RedChannel", false) ? 1 : 0, c.Bool("m_GreenChannel", false) ? 1 : 0, c.Bool("m_BlueChannel", false) ? 1 : 0, c.Bool("m_AlphaChannel", false) ? 1 : 0 };
                var a = c.In(0);
                var o = c.Out(1, a.Size);
                int ra = a.Register, ro = o.Register;
                c.Emit(b =>
                {
                    float[] x = b[ra], d = b[ro];
                    int n = b.Lanes;
                    for (int i = 0; i < d.Length; i++) d[i] = Math.Abs(flags[Math.Min(3, i / n)] - x[i]);
                });
            };
            kernels["ChannelMixerNode"] = c =>
            {
                var mixer = c.Setting("m_ChannelMixer") as JsonObject;
                var red = Row(mixer?["outRed"], 0);
                var green = Row(mixer?["outGreen"], 1);
                var blue = Row(mixer?["outBlue"], 2);
                Color3(c, 0, 1, Array.Empty<int>(), (r, g, b, p, o) =>
                {
                    o[0] = r * red[0] + g * red[1] + b * red[2];
                    o[1] = r * green[0] + g * green[1] + b * green[2];
                    o[2] = r * blue[0] + g * blue[1] + b * blue[2];
                });
            };
            kernels["ColorspaceConversionNode"] = ColorspaceConversion;
            // From (1), To (2), Range (3), Fuzziness (5).
            kernels["ReplaceColorNode"] = c => Color3(c, 0, 4, new[] { 1, 2, 3, 5 }, (r, g, b, p, o) =>
            {
                float dr = p[0] - r, dg = p[1] - g, db = p[2] - b;
                float t = Saturate(((float)Math.Sqrt(dr * dr + dg * dg + db * db) - p[6]) / Math.Max(p[7], 1e-5f));
                o[0] = Lerp(p[3], r, t);
                o[1] = Lerp(p[4], g, t);
                o[2] = Lerp(p[5], b, t);
            }, new[] { 3, 3, 1, 1 });
            kernels["ColorMaskNode"] = ColorMask;
            kernels["NormalStrengthNode"] = c => Color3(c, 0, 2, new[] { 1 }, (x, y, z, p, o) =>
            {
                o[0] = x * p[0];
                o[1] = y * p[0];
                o[2] = Lerp(1, z, Saturate(p[0]));
            });
            kernels["NormalBlendNode"] = NormalBlend;
            kernels["NormalReconstructZNode"] = c =>
            {
                var input = c.In(0, 2);
                var o = c.Out(2, 3);
                int ri = input.Register, ro = o.Register;
                c.Emit(b =>
                {
                    int n = b.Lanes;
                    float[] x = b[ri], d = b[ro];
                    for (int i = 0; i < n; i++)
                    {
                        float nx = x[i], ny = x[n + i];
                        float nz = (float)Math.Sqrt(1 - Saturate(nx * nx + ny * ny));
                        float inverse = 1 / (float)Math.Sqrt(nx * nx + ny * ny + nz * nz);
                        d[i] = nx * inverse;
                        d[n + i] = ny * inverse;
                        d[2 * n + i] = nz * inverse;
                    }
                });
            };
        }

        private static float[] Row(JsonNode? value, int identity)
        {
            var row = PreviewValues.Read(value, 3);
            if (value == null) row[identity] = 1;
            return row;
        }

        private delegate void ColorFunction(float r, float g, float b, float[] parameters, float[] output);

        /// <summary>
        /// A node from a 3-component input (slot <paramref name="input"/>) to a 3-component output,
        /// with the parameters of <paramref name="slots"/> (read at <paramref name="sizes"/>, floats by default) in order.
        /// </summary>
        private static void Color3(KernelContext c, int input, int output, int[] slots, ColorFunction f, int[]? sizes = null)
        {
            sizes ??= Array.ConvertAll(slots, _ => 1);
            var source = c.In(input, 3);
            var operands = new Operand[slots.Length];
            for (int k = 0; k < slots.Length; k++) operands[k] = c.In(slots[k], sizes[k]);
            var o = c.Out(output, 3);
            int rs = source.Register, ro = o.Register, total = 0;
            foreach (int size in sizes) total += size;
            c.Emit(b =>
            {
                int n = b.Lanes;
                float[] x = b[rs], d = b[ro];
                var p = new float[total];
                var result = new float[3];
                for (int i = 0; i < n; i++)
                {
                    int at = 0;
                    foreach (var operand in operands)
                    {
                        var data = b[operand.Register];
                        for (int k = 0; k < operand.Size; k++) p[at++] = data[k * n + i];
                    }
                    f(x[i], x[n + i], x[2 * n + i], p, result);
                    d[i] = result[0];
                    d[n + i] = result[1];
                    d[2 * n + i] = result[2];
                }
            });
        }

        private static void Blend(KernelContext c)
        {
            int mode = c.Int("m_BlendMode", 15);
            Func<float, float, float> blend = BlendMode(mode);
            int size = c.OutSize(2);
            var baseColor = c.In(0, size);
            var layer = c.In(1, size);
            var opacity = c.In(3, 1);
            var o = c.Out(2, size);
            int rb = baseColor.Register, rl = layer.Register, rop = opacity.Register, ro = o.Register;
            c.Emit(b =>
            {
                int n = b.Lanes;
                float[] x = b[rb], s = b[rl], op = b[rop], d = b[ro];
                for (int i = 0; i < d.Length; i++) d[i] = Lerp(x[i], blend(x[i], s[i]), op[i % n]);
            });
        }

        /// <summary>Blend mode <paramref name="mode"/> (Unity's BlendMode order) of base b and blend s, before opacity.</summary>
        public static Func<float, float, float> BlendMode(int mode) => mode switch
        {
            0 => (b, s) => 1 - (1 - s) / (b + 1e-12f),
            1 => Math.Min,
            2 => (b, s) => Math.Abs(s - b),
            3 => (b, s) => b / (1 - Math.Max(1e-6f, Math.Min(s, 1 - 1e-6f))),
            4 => (b, s) => b / (s + 1e-12f),
            5 => (b, s) => s + b - 2 * s * b,
            6 => (b, s) => s <= 0.5f ? 2 * b * s : 1 - 2 * (1 - b) * (1 - s),
            7 => (b, s) => s >= 1 - b ? 1 : 0,
            8 => Math.Max,
            9 => (b, s) => b + s - 1,
            10 => (b, s) => b + s,
            11 => (b, s) => s < 0.5f ? Math.Max(b + 2 * s - 1, 0) : Math.Min(b + 2 * (s - 0.5f), 1),
            12 => (b, s) => s + 2 * b - 1,
            13 => (b, s) => b * s,
            14 => (b, s) => 1 - Math.Abs(1 - s - b),
            15 => (b, s) => b <= 0.5f ? 2 * b * s : 1 - 2 * (1 - b) * (1 - s),
            16 => (b, s) => s >= 0.5f ? Math.Max(2 * (b - 0.5f), s) : Math.Min(2 * b, s),
            17 => (b, s) => 1 - (1 - s) * (1 - b),
            18 => (b, s) => s >= 0.5f ? (float)Math.Sqrt(b) * (2 * s - 1) + 2 * b * (1 - s) : 2 * b * s + b * b * (1 - 2 * s),
            19 => (b, s) => b - s,
            20 => (b, s) =>
            {
                b = Math.Max(1e-6f, Math.Min(b, 1 - 1e-6f));
                return b >= 0.5f ? s / (2 * (1 - b)) : 1 - (1 - s) / (2 * b);
            },
            _ => (b, s) => s, // 21 Overwrite: lerp(Base, Blend, Opacity)
        };

        private static void ColorspaceConversion(KernelContext c)
        {
            var conversion = c.Setting("m_Conversion") as JsonObject;
            int from = PreviewValues.Int(conversion?["from"], 0), to = PreviewValues.Int(conversion?["to"], 1);
            Color3(c, 0, 1, Array.Empty<int>(), (r, g, b, p, o) =>
            {
                // Through linear: 0 RGB (sRGB), 1 Linear, 2 HSV.
                float lr = r, lg = g, lb = b;
                if (from == 0) { lr = ColorMath.SrgbToLinear(r); lg = ColorMath.SrgbToLinear(g); lb = ColorMath.SrgbToLinear(b); }
                else if (from == 2)
                {
                    ColorMath.HsvToRgb(r, g, b, out float sr, out float sg, out float sb);
                    lr = ColorMath.SrgbToLinear(sr); lg = ColorMath.SrgbToLinear(sg); lb = ColorMath.SrgbToLinear(sb);
                }
                if (from == to) { o[0] = r; o[1] = g; o[2] = b; return; }
                if (to == 1) { o[0] = lr; o[1] = lg; o[2] = lb; return; }
                float nr = ColorMath.LinearToSrgb(lr), ng = ColorMath.LinearToSrgb(lg), nb = ColorMath.LinearToSrgb(lb);
                if (to == 0) { o[0] = nr; o[1] = ng; o[2] = nb; return; }
                ColorMath.RgbToHsv(nr, ng, nb, out o[0], out o[1], out o[2]);
            });
        }

        private static void ColorMask(KernelContext c)
        {
            var input = c.In(0, 3);
            var mask = c.In(1, 3);
            var range = c.In(2, 1);
            var fuzziness = c.In(4, 1);
            var o = c.Out(3, 1);
            int ri = input.Register, rm = mask.Register, rr = range.Register, rf = fuzziness.Register, ro = o.Register;
            c.Emit(b =>
            {
                int n = b.Lanes;
                float[] x = b[ri], m = b[rm], r = b[rr], f = b[rf], d = b[ro];
                for (int i = 0; i < n; i++)
                {
                    float dr = m[i] - x[i], dg = m[n + i] - x[n + i], db = m[2 * n + i] - x[2 * n + i];
                    d[i] = Saturate(1 - ((float)Math.Sqrt(dr * dr + dg * dg + db * db) - r[i]) / Math.Max(f[i], 1e-5f));
                }
            });
        }

        private static void NormalBlend(KernelContext c)
        {
            bool reoriented = c.Int("m_BlendMode", 0) == 1;
            var a = c.In(0, 3);
            var bv = c.In(1, 3);
            var o = c.Out(2, 3);
            int ra = a.Register, rb = bv.Register, ro = o.Register;
            c.Emit(batch =>
            {
                int n = batch.Lanes;
                float[] x = batch[ra], y = batch[rb], d = batch[ro];
                for (int i = 0; i < n; i++)
                {
                    float ax = x[i], ay = x[n + i], az = x[2 * n + i], bx = y[i], by = y[n + i], bz = y[2 * n + i];
                    float ox, oy, oz;
                    if (reoriented)
                    {
                        float tx = ax, ty = ay, tz = az + 1, ux = -bx, uy = -by, uz = bz;
                        float dot = tx * ux + ty * uy + tz * uz;
                        ox = tx / tz * dot - ux;
                        oy = ty / tz * dot - uy;
                        oz = tz / tz * dot - uz;
                    }
                    else
                    {
                        ox = ax + bx;
                        oy = ay + by;
                        oz = az * bz;
                        // SafeNormalize: a zero vector stays zero.
                        float length2 = ox * ox + oy * oy + oz * oz;
                        float inverse = length2 > float.Epsilon ? 1 / (float)Math.Sqrt(length2) : 0;
                        ox *= inverse; oy *= inverse; oz *= inverse;
                    }
                    d[i] = ox;
                    d[n + i] = oy;
                    d[2 * n + i] = oz;
                }
            });
        }
    }
}
