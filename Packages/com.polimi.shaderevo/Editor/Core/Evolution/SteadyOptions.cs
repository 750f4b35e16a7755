#nullable enable
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// The steady state's own settings (<see cref="SteadyScheme"/>): how many offspring a step makes, the
    /// tournament, the block locks and the look check. A baseline session keeps them too, for replacing a
    /// member whose shader does not compile, which it does as the steady state does.
    /// </summary>
    public sealed class SteadyOptions
    {
        /// <summary>Offspring made (and individuals removed) per step.</summary>
        public int OffspringPerStep { get; set; } = 2;

        /// <summary>How many individuals each tournament compares.</summary>
        public int TournamentSize { get; set; } = 3;

        /// <summary>
        /// The locked blocks, named as <c>shaderevo info</c> prints them (<c>BaseColor</c>, <c>NormalTS</c>):
        /// no mutation or crossover changes what feeds them. Replace the list to change it.
        /// </summary>
        public IReadOnlyList<string> Locks { get; set; } = System.Array.Empty<string>();

        /// <summary>
        /// Whether offspring are also judged by their software preview (the look check): one that
        /// shows nothing, one flat colour, or the same picture as a parent, sibling or member is bred again.
        /// </summary>
        public bool LookCheck { get; set; } = true;

        /// <summary>Previews closer than this (the preview's image distance, 0..1) look alike; 0.01 is about a mean ΔE of 0.5 over the tile.</summary>
        public double LookAlikeDistance { get; set; } = 0.01;

        /// <summary>
        /// How two previews are judged the same picture. The default, <see cref="LookAlikeMeasure.LargestLocalChange"/>, is the
        /// rule that matched a person's judgement (docs/look-alike.md); a session file without it uses the tile distance, the rule before there was a choice.
        /// </summary>
        public LookAlikeMeasure LookAlike { get; set; } = LookAlikeMeasure.LargestLocalChange;

        /// <summary>
        /// With <see cref="LookAlikeMeasure.LargestLocalChange"/>: previews whose largest 8x8-window mean ΔE is under this look alike
        /// (8 separated the pairs a person called the same from those they called different, docs/look-alike.md).
        /// </summary>
        public double LocalLookAlike { get; set; } = 8;

        /// <summary>Who leaves to make room for offspring (default: <see cref="ReplacementRule.Random"/>).</summary>
        public ReplacementRule Replacement { get; set; } = ReplacementRule.Random;

        /// <summary>
        /// How many offspring a "more like this" step breeds from its one tile (null: the population size − 2); a step
        /// makes fewer when fewer members may leave.
        /// </summary>
        public int? LikeOffspring { get; set; }

        /// <summary>A preview whose object is within this many ΔE of one colour (95% of its pixels) is flat.</summary>
        public double FlatSpread { get; set; } = 2.0;

        /// <summary>
        /// The pre-screen (<see cref="IOffspringScreen"/>): how many candidates a step breeds per offspring wanted, of
        /// which the preference model shows the best (default <see cref="DefaultScreen"/>, the benchmark's choice); null breeds
        /// each offspring once, unscreened, as a session file without it does.
        /// </summary>
        public int? Screen { get; set; } = DefaultScreen;

        /// <summary>The pre-screen's candidates per offspring unless told (docs/thumbs-to-target.md, the ablation).</summary>
        public const int DefaultScreen = 4;

        /// <summary>The fewest and most candidates per offspring <see cref="Screen"/> may ask for.</summary>
        public const int MinScreen = 2, MaxScreen = 16;

        /// <summary>
        /// Whether the mutation mix also jitters every unlocked constant at once (<see cref="Operators.JitterConstantsMutation"/>, its
        /// step adapted to the votes by <see cref="JitterStep"/>); off by default, so the mix is the seven standard mutations.
        /// </summary>
        public bool JitterConstants { get; set; }

        /// <summary>A copy.</summary>
        public SteadyOptions Clone() => (SteadyOptions)MemberwiseClone();

        /// <summary>What is wrong with these options in a population of <paramref name="populationSize"/>, one line each (empty when they can be used).</summary>
        public IReadOnlyList<string> Problems(int populationSize)
        {
            var problems = new List<string>();
            if (OffspringPerStep < 1) problems.Add($"offspring per step must be at least 1 (is {OffspringPerStep})");
            // Two parents stay and the offspring must replace others, so at least offspring + 2 individuals.
            if (populationSize < OffspringPerStep + 2)
                problems.Add($"population size must be at least offspring per step + 2 = {OffspringPerStep + 2} (is {populationSize})");
            if (TournamentSize < 1 || TournamentSize > populationSize - 1)
                problems.Add($"tournament size must be between 1 and population size - 1 = {populationSize - 1} (is {TournamentSize})");
            if (!(LookAlikeDistance >= 0 && LookAlikeDistance <= 1)) problems.Add($"the look-alike distance must be between 0 and 1 (is {LookAlikeDistance})");
            if (!(LocalLookAlike >= 0 && LocalLookAlike <= 100)) problems.Add($"the local look-alike difference must be between 0 and 100 ΔE (is {LocalLookAlike})");
            if (LookAlike != LookAlikeMeasure.TileDistance && LookAlike != LookAlikeMeasure.LargestLocalChange) problems.Add($"the look-alike measure must be tile or local (is {LookAlike})");
            if (Replacement != ReplacementRule.Random && Replacement != ReplacementRule.Worst) problems.Add($"the replacement must be random or worst (is {Replacement})");
            if (LikeOffspring is int like && (like < 1 || like > populationSize - 2))
                problems.Add($"offspring per \"more like this\" must be between 1 and population size - 2 = {populationSize - 2} (is {like})");
            if (Screen is int k && (k < MinScreen || k > MaxScreen)) problems.Add($"the screen breeds {MinScreen} to {MaxScreen} candidates per offspring, or is off (is {k})");
            if (!(FlatSpread >= 0 && FlatSpread <= 100)) problems.Add($"the flat spread must be between 0 and 100 ΔE (is {FlatSpread})");
            return problems;
        }
    }
}
