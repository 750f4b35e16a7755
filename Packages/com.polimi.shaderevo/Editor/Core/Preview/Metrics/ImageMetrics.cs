#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Preview.Metrics
{
    /// <summary>
    /// How different two previews look, and whether one is worth a tile. The distance combines
    /// structure and colour: <c>0.5 · (1 − SSIM) + 0.5 · min(1, ΔE / 25)</c>, where SSIM is the mean
    /// structural similarity of the sRGB luma over 8x8 windows (stride 4, Wang et al.'s constants) and
    /// ΔE the mean CIE76 difference in CIELAB (D65) per pixel: 0 for identical images, about 0.01 for
    /// changes a user does not notice, 0.5 and more for different pictures.
    /// </summary>
    public static class ImageMetrics
    {
        private const int Window = 8;
        private const int Stride = 4;

        /// <summary>The perceptual distance between two previews of the same size, in [0, 1].</summary>
        public static double Distance(PreviewImage a, PreviewImage b) => MaskedDistance(a, b, null);

        /// <summary>
        /// The distance of <see cref="Distance(PreviewImage, PreviewImage)"/> over the object only: the pixels
        /// either preview's object covers. The background is the scene, the same behind every graph, so it says
        /// nothing about how alike two shaders look; SSIM keeps the windows holding such a pixel (the rest read
        /// as black in both) and ΔE is the mean over those pixels. 0 when neither shows an object.
        /// </summary>
        public static double ObjectDistance(PreviewImage a, PreviewImage b)
        {
            if (a.Width != b.Width || a.Height != b.Height) throw new ArgumentException("compare previews of the same size");
            var mask = new bool[a.Covered.Length];
            bool any = false;
            for (int p = 0; p < mask.Length; p++) any |= mask[p] = a.Covered[p] || b.Covered[p];
            return any ? MaskedDistance(a, b, mask) : 0;
        }

        private static double MaskedDistance(PreviewImage a, PreviewImage b, bool[]? mask)
        {
            if (a.Width != b.Width || a.Height != b.Height) throw new ArgumentException("compare previews of the same size");
            double ssim = Ssim(Luma(a, mask), Luma(b, mask), a.Width, a.Height, mask);
            var labA = Lab(a);
            var labB = Lab(b);
            double sum = 0;
            int pixels = 0;
            for (int i = 0; i < labA.Length; i += 3)
            {
                if (mask != null && !mask[i / 3]) continue;
                double dl = labA[i] - labB[i], da = labA[i + 1] - labB[i + 1], db = labA[i + 2] - labB[i + 2];
                sum += Math.Sqrt(dl * dl + da * da + db * db);
                pixels++;
            }
            double deltaE = sum / pixels;
            if (double.IsNaN(ssim) || double.IsNaN(deltaE)) return 1;
            return 0.5 * (1 - Math.Max(0, Math.Min(1, ssim))) + 0.5 * Math.Min(1, deltaE / 25);
        }

        /// <summary>
        /// The largest local change between two previews of the same size: the largest mean CIE76 ΔE over an 8x8 window
        /// (stride 4, the SSIM windows). A highlight that appears or goes is a large change in a few windows, which a mean
        /// over the tile dilutes; a faint shift over the whole object is a small one everywhere. 0 for identical images.
        /// </summary>
        public static double LargestLocalChange(PreviewImage a, PreviewImage b)
        {
            if (a.Width != b.Width || a.Height != b.Height) throw new ArgumentException("compare previews of the same size");
            var labA = Lab(a);
            var labB = Lab(b);
            var delta = new double[a.Width * a.Height];
            for (int p = 0; p < delta.Length; p++)
            {
                double dl = labA[p * 3] - labB[p * 3], da = labA[p * 3 + 1] - labB[p * 3 + 1], db = labA[p * 3 + 2] - labB[p * 3 + 2];
                delta[p] = Math.Sqrt(dl * dl + da * da + db * db);
            }
            double largest = 0;
            for (int top = 0; top + Window <= a.Height; top += Stride)
                for (int left = 0; left + Window <= a.Width; left += Stride)
                {
                    double sum = 0;
                    for (int j = top; j < top + Window; j++)
                        for (int i = left; i < left + Window; i++)
                            sum += delta[j * a.Width + i];
                    largest = Math.Max(largest, sum / (Window * Window));
                }
            return largest;
        }

        /// <summary>
        /// Why a preview would waste a tile, or null when it does not: NaN or infinite values, an
        /// object covering under 1% of the image (it vanished), all black, or nearly one colour over the
        /// object (95% of its pixels within <paramref name="uniformSpread"/> ΔE of its mean colour).
        /// </summary>
        public static string? Degenerate(PreviewImage image, double uniformSpread = 2.0)
        {
            int covered = 0;
            for (int p = 0; p < image.Covered.Length; p++)
            {
                if (!image.Covered[p]) continue;
                covered++;
                for (int k = 0; k < 3; k++)
                    if (float.IsNaN(image.Pixels[p * 4 + k]) || float.IsInfinity(image.Pixels[p * 4 + k])) return "it shows NaN or infinite values";
            }
            if (covered < image.Covered.Length / 100) return "it shows nothing: the object is gone";
            var lab = Lab(image);
            double l = 0, a = 0, b = 0, brightest = 0;
            for (int p = 0; p < image.Covered.Length; p++)
            {
                if (!image.Covered[p]) continue;
                l += lab[p * 3];
                a += lab[p * 3 + 1];
                b += lab[p * 3 + 2];
                brightest = Math.Max(brightest, lab[p * 3]);
            }
            if (brightest < 3) return "it is black";
            l /= covered;
            a /= covered;
            b /= covered;
            var spread = new List<double>(covered);
            for (int p = 0; p < image.Covered.Length; p++)
            {
                if (!image.Covered[p]) continue;
                double dl = lab[p * 3] - l, da = lab[p * 3 + 1] - a, db = lab[p * 3 + 2] - b;
                spread.Add(Math.Sqrt(dl * dl + da * da + db * db));
            }
            spread.Sort();
            return spread[(int)(0.95 * (spread.Count - 1))] < uniformSpread ? "it is one flat colour" : null;
        }

        /// <summary>How much the lightness varies over the object: the standard deviation of CIELAB L* over covered pixels (0 when none).</summary>
        public static double Contrast(PreviewImage image)
        {
            var lab = Lab(image);
            double sum = 0, squares = 0;
            int covered = 0;
            for (int p = 0; p < image.Covered.Length; p++)
            {
                if (!image.Covered[p]) continue;
                covered++;
                sum += lab[p * 3];
                squares += lab[p * 3] * lab[p * 3];
            }
            if (covered == 0) return 0;
            double mean = sum / covered;
            return Math.Sqrt(Math.Max(0, squares / covered - mean * mean));
        }

        /// <summary>How colourful the object is: the mean CIELAB chroma (√(a*² + b*²)) over covered pixels (0 when none).</summary>
        public static double Colourfulness(PreviewImage image)
        {
            var lab = Lab(image);
            double sum = 0;
            int covered = 0;
            for (int p = 0; p < image.Covered.Length; p++)
            {
                if (!image.Covered[p]) continue;
                covered++;
                sum += Math.Sqrt(lab[p * 3 + 1] * lab[p * 3 + 1] + lab[p * 3 + 2] * lab[p * 3 + 2]);
            }
            return covered == 0 ? 0 : sum / covered;
        }

        /// <summary>sRGB luma (Rec. 709 weights on the encoded values) per pixel, NaN as 0, and 0 outside <paramref name="mask"/> when there is one.</summary>
        private static double[] Luma(PreviewImage image, bool[]? mask)
        {
            var luma = image.Luma ??= LumaOf(image);
            if (mask == null) return luma;
            var masked = new double[luma.Length];
            for (int p = 0; p < luma.Length; p++)
                if (mask[p]) masked[p] = luma[p];
            return masked;
        }

        private static double[] LumaOf(PreviewImage image)
        {
            var luma = new double[image.Width * image.Height];
            for (int p = 0; p < luma.Length; p++)
                luma[p] = 0.2126 * Encoded(image.Pixels[p * 4]) + 0.7152 * Encoded(image.Pixels[p * 4 + 1]) + 0.0722 * Encoded(image.Pixels[p * 4 + 2]);
            return luma;
        }

        private static double Encoded(float linear) => float.IsNaN(linear) ? 0 : ColorMath.LinearToSrgb(Math.Max(0, Math.Min(1, linear)));

        /// <summary>Mean SSIM over windows (those holding a pixel of <paramref name="mask"/> when there is one), with C1 = (0.01)², C2 = (0.03)² for values in [0, 1].</summary>
        private static double Ssim(double[] x, double[] y, int width, int height, bool[]? mask)
        {
            const double c1 = 0.0001, c2 = 0.0009;
            double total = 0;
            int windows = 0;
            for (int top = 0; top + Window <= height; top += Stride)
                for (int left = 0; left + Window <= width; left += Stride)
                {
                    if (mask != null && !Touches(mask, width, top, left)) continue;
                    double mx = 0, my = 0;
                    for (int j = top; j < top + Window; j++)
                        for (int i = left; i < left + Window; i++)
                        {
                            mx += x[j * width + i];
                            my += y[j * width + i];
                        }
                    const int n = Window * Window;
                    mx /= n;
                    my /= n;
                    double vx = 0, vy = 0, cov = 0;
                    for (int j = top; j < top + Window; j++)
                        for (int i = left; i < left + Window; i++)
                        {
                            double dx = x[j * width + i] - mx, dy = y[j * width + i] - my;
                            vx += dx * dx;
                            vy += dy * dy;
                            cov += dx * dy;
                        }
                    vx /= n - 1;
                    vy /= n - 1;
                    cov /= n - 1;
                    total += (2 * mx * my + c1) * (2 * cov + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
                    windows++;
                }
            return windows == 0 ? 1 : total / windows;
        }

        private static bool Touches(bool[] mask, int width, int top, int left)
        {
            for (int j = top; j < top + Window; j++)
                for (int i = left; i < left + Window; i++)
                    if (mask[j * width + i]) return true;
            return false;
        }

        /// <summary>CIELAB (D65) of every pixel's linear RGB (clamped to [0, 1]), three values per pixel; computed once per image, not to be changed.</summary>
        internal static double[] Lab(PreviewImage image) => image.Lab ??= LabOf(image);

        private static double[] LabOf(PreviewImage image)
        {
            int count = image.Width * image.Height;
            var lab = new double[count * 3];
            for (int p = 0; p < count; p++)
            {
                double r = Clamp(image.Pixels[p * 4]), g = Clamp(image.Pixels[p * 4 + 1]), b = Clamp(image.Pixels[p * 4 + 2]);
                double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
                double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
                double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
                double fx = F(x), fy = F(y), fz = F(z);
                lab[p * 3] = 116 * fy - 16;
                lab[p * 3 + 1] = 500 * (fx - fy);
                lab[p * 3 + 2] = 200 * (fy - fz);
            }
            return lab;
        }

        private static double Clamp(float v) => float.IsNaN(v) ? 0 : Math.Max(0, Math.Min(1, v));

        private static double F(double t) => t > 216.0 / 24389 ? Math.Pow(t, 1.0 / 3) : (24389.0 / 27 * t + 16) / 116;
    }
}
