using System;
using System.Runtime.InteropServices;
using Polimi.ShaderEvo.Core.Preview;
using SkiaSharp;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>Image files through SkiaSharp: previews out as PNG, project textures in for the preview.</summary>
    internal static class ImageFiles
    {
        /// <summary>The image as PNG bytes (8-bit sRGB, opaque).</summary>
        public static byte[] Png(PreviewImage image)
        {
            var info = new SKImageInfo(image.Width, image.Height, SKColorType.Rgba8888, SKAlphaType.Unpremul);
            using var bitmap = new SKBitmap(info);
            var bytes = image.ToSrgbBytes();
            Marshal.Copy(bytes, 0, bitmap.GetPixels(), bytes.Length);
            using var encoded = bitmap.Encode(SKEncodedImageFormat.Png, 100);
            return encoded.ToArray();
        }

        /// <summary>
        /// An image file as raw RGBA in 0..1, not premultiplied, bottom row first (as UVs count); null when
        /// SkiaSharp cannot decode it (PSD, EXR, TGA...).
        /// </summary>
        public static PreviewTexture? Decode(string path)
        {
            using var codec = SKCodec.Create(path);
            if (codec == null) return null;
            // Straight into unpremultiplied RGBA: a texture's colour must not be darkened by its own alpha.
            var info = new SKImageInfo(codec.Info.Width, codec.Info.Height, SKColorType.Rgba8888, SKAlphaType.Unpremul);
            using var bitmap = new SKBitmap(info);
            var result = codec.GetPixels(info, bitmap.GetPixels());
            if (result != SKCodecResult.Success && result != SKCodecResult.IncompleteInput) return null;
            int width = info.Width, height = info.Height;
            var bytes = new byte[width * height * 4];
            Marshal.Copy(bitmap.GetPixels(), bytes, 0, bytes.Length);
            var texels = new float[bytes.Length];
            for (int y = 0; y < height; y++)
            {
                int from = (height - 1 - y) * width * 4, to = y * width * 4;
                for (int i = 0; i < width * 4; i++) texels[to + i] = bytes[from + i] / 255f;
            }
            return new PreviewTexture(width, height, texels);
        }
    }
}
