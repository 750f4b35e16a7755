#nullable enable
using System;
using System.Linq;

namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>
    /// Moves every constant a constant mutation may move (<see cref="PerturbConstantMutation.Candidates"/>: the
    /// unlocked values, colours, vectors and property defaults) at once, each by its own normal step: constants
    /// that must move together to approach a look move in one mutation, not one per step. The deviation is
    /// <see cref="Scale"/> times the strength's step for the constant's blocks, so the strength and the locks mean what they
    /// mean for <see cref="PerturbConstantMutation"/>; the scale is the session's adaptive jitter step (<c>JitterStep</c>).
    /// </summary>
    public sealed class JitterConstantsMutation : IMutation
    {
        /// <summary>The mutation's name, which begins its record line (how a session finds the offspring it made).</summary>
        public const string RecordName = "jitter constants";

        private double scale = 1.0;

        /// <inheritdoc />
        public string Name => RecordName;

        /// <summary>The factor on each constant's step (above 0); the breeder sets it before each step from the user's votes.</summary>
        public double Scale
        {
            get => scale;
            set => scale = value > 0 && !double.IsInfinity(value) ? value : throw new ArgumentOutOfRangeException(nameof(value), value, "the jitter scale must be a positive number");
        }

        /// <inheritdoc />
        public MutationOutcome Apply(MutationContext context)
        {
            var candidates = PerturbConstantMutation.Candidates(context);
            if (candidates.Count == 0) return MutationOutcome.Unchanged;
            foreach (var leaf in candidates) PerturbConstantMutation.Move(leaf, scale * context.StepFraction(leaf.Node), context.Random);
            string first = candidates.First().Description;
            return MutationOutcome.Changed($"{Name}: {candidates.Count} constant{(candidates.Count == 1 ? "" : "s")} ({first}{(candidates.Count > 1 ? ", ..." : "")}) at {scale:0.###}x the strength's step");
        }
    }
}
