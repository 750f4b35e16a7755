#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Preview.Metrics;

namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>
    /// What the preference model knows of a tile: numbers from its look check's previews (<see cref="Preview.PreviewJudge"/>,
    /// no render of its own), averaged over the frames a person watching it sees: the mean CIELAB of each cell of a
    /// <see cref="Grid"/> x <see cref="Grid"/> grid (row by row, L*, a*, b* each), the spread of L* over the object
    /// (its standard deviation) and the edge energy (the mean magnitude of L*'s gradient over the tile).
    /// </summary>
    public static class PreviewFeatures
    {
        /// <summary>Cells across and down.</summary>
        public const int Grid = 6;

        /// <summary>How many numbers describe a tile: 3 per cell, the spread and the edge energy.</summary>
        public const int Count = Grid * Grid * 3 + 2;

        /// <summary>The features of a tile seen as <paramref name="frames"/> (one image, or the frames of a moving tile, all the same size).</summary>
        public static double[] Of(IReadOnlyList<PreviewImage> frames)
        {
            if (frames.Count == 0) throw new ArgumentException("a tile is seen in at least one frame", nameof(frames));
            var features = new double[Count];
            foreach (var frame in frames) Add(frame, features);
            for (int i = 0; i < Count; i++) features[i] /= frames.Count;
            return features;
        }

        private static void Add(PreviewImage image, double[] features)
        {
            int width = image.Width, height = image.Height;
            var lab = ImageMetrics.Lab(image);
            var cells = new double[Grid * Grid * 3];
            var counts = new int[Grid * Grid];
            for (int y = 0; y < height; y++)
                for (int x = 0; x < width; x++)
                {
                    int cell = y * Grid / height * Grid + x * Grid / width;
                    int p = (y * width + x) * 3;
                    counts[cell]++;
                    for (int k = 0; k < 3; k++) cells[cell * 3 + k] += lab[p + k];
                }
            for (int c = 0; c < cells.Length; c++) features[c] += counts[c / 3] == 0 ? 0 : cells[c] / counts[c / 3];
            features[Count - 2] += ImageMetrics.Contrast(image);
            features[Count - 1] += EdgeEnergy(lab, width, height);
        }

        /// <summary>The mean magnitude of L*'s forward differences over the tile.</summary>
        private static double EdgeEnergy(double[] lab, int width, int height)
        {
            if (width < 2 || height < 2) return 0;
            double sum = 0;
            for (int y = 0; y < height - 1; y++)
                for (int x = 0; x < width - 1; x++)
                {
                    double l = lab[(y * width + x) * 3];
                    double dx = lab[(y * width + x + 1) * 3] - l, dy = lab[((y + 1) * width + x) * 3] - l;
                    sum += Math.Sqrt(dx * dx + dy * dy);
                }
            return sum / ((width - 1) * (height - 1));
        }
    }
}
