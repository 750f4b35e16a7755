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
    /// scene, not the shader), averaged over the frames at <see cref="Frames"/> when either of them moves
    /// (<see cref="PreviewJudge.Animated"/>: a person watching a tile sees its animation), at time 0 otherwise.
    /// Each graph's distance is measured once (by fingerprint).
    /// </summary>
    public sealed class UserEyes
    {
        /// <summary>The times looked at, in seconds, when the target or the tile is animated (<see cref="PreviewJudge.Frames"/>).</summary>
        public static IReadOnlyList<float> Frames => PreviewJudge.Frames;

        private readonly PreviewJudge judge;
        private readonly bool targetMoves;
        private readonly PreviewImage[] target;
        private readonly Dictionary<string, double> distances = new Dictionary<string, double>(StringComparer.Ordinal);

        /// <summary>Eyes on <paramref name="target"/>, seeing previews rendered by <paramref name="judge"/>.</summary>
        public UserEyes(GraphDocument target, PreviewJudge judge)
        {
            this.judge = judge;
            string print = GraphFingerprint.Of(target);
            targetMoves = judge.Animated(target, print);
            this.target = FramesOf(target, print, targetMoves);
        }

        /// <summary>The distance of <paramref name="graph"/> (whose fingerprint is <paramref name="fingerprint"/>) to the target, in [0, 1].</summary>
        public double Distance(GraphDocument graph, string fingerprint)
        {
            if (distances.TryGetValue(fingerprint, out double known)) return known;
            bool moving = targetMoves || judge.Animated(graph, fingerprint);
            var frames = FramesOf(graph, fingerprint, moving);
            double sum = 0;
            for (int f = 0; f < frames.Length; f++)
                sum += ImageMetrics.ObjectDistance(frames[f], target[f < target.Length ? f : 0]);
            return distances[fingerprint] = sum / frames.Length;
        }

        /// <summary>The distance of <paramref name="graph"/> to the target (its fingerprint computed here).</summary>
        public double Distance(GraphDocument graph) => Distance(graph, GraphFingerprint.Of(graph));

        private PreviewImage[] FramesOf(GraphDocument graph, string print, bool moving)
        {
            if (!moving) return new[] { judge.Preview(graph, print) };
            var frames = new PreviewImage[Frames.Count];
            for (int f = 0; f < frames.Length; f++) frames[f] = judge.PreviewAt(graph, print, Frames[f]);
            return frames;
        }
    }
}
