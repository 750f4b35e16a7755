#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Preview.Metrics
{
    /// <summary>A rendered preview: linear RGBA per pixel, rows from the top, and which pixels the object covers.</summary>
    public sealed class PreviewImage
    {
        /// <summary>An image of <paramref name="width"/> × <paramref name="height"/> pixels, all zero.</summary>
        public PreviewImage(int width, int height)
        {
            Width = width;
            Height = height;
            Pixels = new float[width * height * 4];
            Covered = new bool[width * height];
        }

        /// <summary>Pixels across.</summary>
        public int Width { get; }

        /// <summary>Pixels down.</summary>
        public int Height { get; }

        /// <summary>Linear RGBA, four floats per pixel, row by row from the top left.</summary>
        public float[] Pixels { get; }

        /// <summary>Whether the object covers each pixel (the rest is background).</summary>
        public bool[] Covered { get; }

        /// <summary>
        /// The CIELAB of every pixel, computed by the metrics when the image is first measured and kept: a preview is
        /// compared with many others, and its pixels are final by then.
        /// </summary>
        internal double[]? Lab { get; set; }

        /// <summary>The sRGB luma of every pixel, kept as <see cref="Lab"/> is.</summary>
        internal double[]? Luma { get; set; }

        /// <summary>
        /// The pixels as 8-bit sRGB RGBA (what a linear project shows on screen), NaN as black, top row
        /// first, or bottom row first as Unity's textures hold them when <paramref name="bottomRowFirst"/>.
        /// </summary>
        public byte[] ToSrgbBytes(bool bottomRowFirst = false)
        {
            var bytes = new byte[Pixels.Length];
            int row = Width * 4;
            for (int i = 0; i < Pixels.Length; i++)
            {
                float value = Pixels[i];
                if (float.IsNaN(value)) value = 0;
                if (i % 4 != 3) value = ColorMath.LinearToSrgb(Math.Max(0, Math.Min(1, value)));
                int to = bottomRowFirst ? (Height - 1 - i / row) * row + i % row : i;
                bytes[to] = (byte)Math.Round(Math.Max(0, Math.Min(1, value)) * 255);
            }
            return bytes;
        }
    }
}
