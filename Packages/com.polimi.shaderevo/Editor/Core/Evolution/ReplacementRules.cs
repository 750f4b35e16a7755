#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>The one place a <see cref="ReplacementRule"/> becomes its <see cref="IReplacement"/>, and its name in files and commands.</summary>
    public static class ReplacementRules
    {
        /// <summary>The replacement of <paramref name="rule"/>.</summary>
        public static IReplacement For(ReplacementRule rule) => rule switch
        {
            ReplacementRule.Random => new RandomReplacement(),
            ReplacementRule.Worst => new WorstReplacement(),
            _ => throw new ArgumentOutOfRangeException(nameof(rule), rule, "the replacement must be random or worst"),
        };

        /// <summary>The rule as session files and <c>--replace</c> spell it.</summary>
        public static string Name(ReplacementRule rule) => rule switch
        {
            ReplacementRule.Random => "random",
            ReplacementRule.Worst => "worst",
            _ => throw new ArgumentOutOfRangeException(nameof(rule), rule, "the replacement must be random or worst"),
        };

        /// <summary>The rule spelled <paramref name="name"/> (<see cref="Name"/>), or null.</summary>
        public static ReplacementRule? FromName(string name) => name switch
        {
            "random" => ReplacementRule.Random,
            "worst" => ReplacementRule.Worst,
            _ => (ReplacementRule?)null,
        };
    }
}
