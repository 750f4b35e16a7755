#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>
    /// How the simulated user behaves (<see cref="SimulatedUser"/>) and when it stops. Every thumb,
    /// parent, "more like this" and save counts as one action; going on to the next step is no action but counted as a step
    /// (and its click is in the user's time, <see cref="Time"/>).
    /// </summary>
    public sealed class UserRule
    {
        /// <summary>Thumbs up on this many closest tiles, thumbs down on this many farthest.</summary>
        public int Votes { get; set; } = 2;

        /// <summary>Every this many steps the user picks the two closest tiles as parents itself (two actions) instead of voting.</summary>
        public int PickEvery { get; set; } = 4;

        /// <summary>Success: a tile this close to the target (<see cref="Preview.Metrics.ImageMetrics.Distance"/>).</summary>
        public double Threshold { get; set; } = 0.1;

        /// <summary>A tile this close, and closer than any saved before, is saved.</summary>
        public double SaveDistance { get; set; } = 0.15;

        /// <summary>Actions the user is willing to spend.</summary>
        public int Budget { get; set; } = 60;

        /// <summary>Steps the user is willing to take (fatigue does not only come from clicks).</summary>
        public int MaxSteps { get; set; } = 60;

        /// <summary>
        /// When set (default <see cref="DefaultLikeMargin"/>), the user says "more like this" (one action,
        /// <see cref="Session.EvolutionSession.BreedLike"/>) of the tile it ranks first whenever that tile's perceived distance
        /// beats the second's by at least this much, instead of voting or picking on that screen; null: never.
        /// </summary>
        public double? LikeMargin { get; set; } = DefaultLikeMargin;

        /// <summary>The like margin unless told: the margin of the suite's ablation (docs/thumbs-to-target.md).</summary>
        public const double DefaultLikeMargin = 0.03;

        /// <summary>
        /// Refine (<see cref="Session.EvolutionSession.StartRefine"/>) the tile it ranks first when it is this close to the target
        /// and not yet within the threshold, once per tile; 0 (the default) never refines. The last approach to a look is
        /// where constants matter, so the save distance (0.15) is the natural setting.
        /// </summary>
        public double RefineWithin { get; set; }

        /// <summary>At most this many picks per refine; it also ends after <see cref="RefineStale"/> picks in a row that bring nothing closer.</summary>
        public int RefineRounds { get; set; } = 8;

        /// <summary>A refine ends after this many picks in a row that bring nothing closer to the target.</summary>
        public int RefineStale { get; set; } = 2;

        /// <summary>The Bradley–Terry temperature of the user's ranking (<see cref="ChoiceNoise"/>); 0 ranks exactly.</summary>
        public double Noise { get; set; }

        /// <summary>The seed of the noise's own random generator.</summary>
        public int NoiseSeed { get; set; } = 1;

        /// <summary>How the user's seconds are modelled.</summary>
        public UserTime Time { get; set; } = new UserTime();

        /// <summary>What is wrong with the rule, one line each.</summary>
        public IReadOnlyList<string> Problems()
        {
            var problems = new List<string>();
            if (Votes < 1) problems.Add($"votes must be at least 1 (is {Votes})");
            if (PickEvery < 1) problems.Add($"pick-every must be at least 1 (is {PickEvery})");
            if (!(Threshold >= 0 && Threshold <= 1)) problems.Add($"the threshold must be between 0 and 1 (is {Threshold})");
            if (!(SaveDistance >= Threshold && SaveDistance <= 1)) problems.Add($"the save distance must be between the threshold and 1 (is {SaveDistance})");
            if (Budget < 1) problems.Add($"the budget must be at least 1 action (is {Budget})");
            if (MaxSteps < 0) problems.Add($"the step limit must be at least 0 (is {MaxSteps})");
            if (LikeMargin is double margin && !(margin > 0 && margin <= 1)) problems.Add($"the like margin must be above 0 and at most 1 (is {margin})");
            if (!(RefineWithin >= 0 && RefineWithin <= 1)) problems.Add($"the refine distance must be between 0 (off) and 1 (is {RefineWithin})");
            if (RefineRounds < 1) problems.Add($"a refine takes at least 1 pick (is {RefineRounds})");
            if (RefineStale < 1) problems.Add($"the refine's stale picks must be at least 1 (is {RefineStale})");
            if (!(Noise >= 0) || double.IsInfinity(Noise)) problems.Add($"the noise must be 0 or more (is {Noise})");
            problems.AddRange(Time.Problems());
            return problems;
        }
    }
}
