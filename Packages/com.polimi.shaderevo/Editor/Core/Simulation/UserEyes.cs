#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Preview.Metrics;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// What the simulated user sees of a tile against the target it has in mind: the distance between
    /// their previews over the object only (<see cref="ImageMetrics.ObjectDistance"/>: the background is the
    /// scene, not the shader), averaged over the frames at <see cref="PreviewJudge.Frames"/> when either of them moves
    /// (<see cref="PreviewJudge.Animated"/>: a person watching a tile sees its animation), at time 0 otherwise.
    /// Each graph's distance is measured once (by fingerprint).
    /// </summary>
    public sealed class UserEyes
    {
        private readonly PreviewJudge judge;
        private readonly IReadOnlyList<PreviewImage> target;
        private readonly Dictionary<string, double> distances = new Dictionary<string, double>(StringComparer.Ordinal);

        /// <summary>Eyes on <paramref name="target"/>, seeing previews rendered by <paramref name="judge"/>.</summary>
        public UserEyes(GraphDocument target, PreviewJudge judge)
        {
            this.judge = judge;
            this.target = judge.Watched(target, GraphFingerprint.Of(target));
        }

        /// <summary>The distance of <paramref name="graph"/> (whose fingerprint is <paramref name="fingerprint"/>) to the target, in [0, 1].</summary>
        public double Distance(GraphDocument graph, string fingerprint)
        {
            if (distances.TryGetValue(fingerprint, out double known)) return known;
            // What the judge says a person watches: one frame of a still graph, which stands for every frame of a moving target.
            var frames = judge.Watched(graph, fingerprint);
            int count = Math.Max(frames.Count, target.Count);
            double sum = 0;
            for (int f = 0; f < count; f++)
                sum += ImageMetrics.ObjectDistance(frames[Math.Min(f, frames.Count - 1)], target[Math.Min(f, target.Count - 1)]);
            return distances[fingerprint] = sum / count;
        }

        /// <summary>The distance of <paramref name="graph"/> to the target (its fingerprint computed here).</summary>
        public double Distance(GraphDocument graph) => Distance(graph, GraphFingerprint.Of(graph));
    }
}
