using System.Collections.Generic;
using System.CommandLine;
using System.CommandLine.Parsing;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// The simulated user's options <c>simulate</c> and <c>simulate-suite</c> share: its noise (one level, or for the
    /// suite several, run in turn), the constants of its modelled time, its "more like this" margin, and the steady-state
    /// sessions' options it is tried with (replacement, pre-screen, look-alike measure, jitter).
    /// </summary>
    internal sealed class SimulateUserOptions
    {
        private const string NoiseHelp = "Bradley–Terry temperature of the user's ranking, in units of distance (0: exact; 0.03 misranks near ties)";

        /// <summary>The noise levels the suite runs unless told: the exact user and a noisy one.</summary>
        public static readonly double[] SuiteNoises = { 0, 0.03 };

        private static readonly UserTime Defaults = new UserTime();
        private static readonly SteadyOptions Session = new SteadyOptions();

        private readonly Option<double>? noise;
        private readonly Option<double[]>? noises;
        private readonly Option<int?> noiseRng = new Option<int?>("--noise-rng") { Description = "Seed of the noise's own random generator (default: the session's --rng)" };
        private readonly Option<double> pointing = Seconds("--time-pointing", "Seconds to point at a tile or button (keystroke-level model's P)", Defaults.Pointing);
        private readonly Option<double> pressing = Seconds("--time-pressing", "Seconds to press it (B)", Defaults.Pressing);
        private readonly Option<double> thinking = Seconds("--time-thinking", "Seconds of thinking per screen (M)", Defaults.Thinking);
        private readonly Option<double> newTile = Seconds("--time-new-tile", "Seconds to inspect a tile not seen before", Defaults.NewTile);
        private readonly Option<double> seenTile = Seconds("--time-seen-tile", "Seconds to glance at a tile seen before", Defaults.SeenTile);

        private readonly Option<string?> likeMargin = new Option<string?>("--like-margin")
        {
            Description = $"The user says \"more like this\" of the tile it ranks first when its perceived distance beats the second's by this much, or off (never) (steady mode) [default: {UserRule.DefaultLikeMargin.ToString(System.Globalization.CultureInfo.InvariantCulture)}]",
        };
        private readonly Option<string?> replace = new Option<string?>("--replace")
        {
            Description = $"Steady-state replacement: random or worst (the lowest-scored unsaved non-parents leave first) [default: {ReplacementRules.Name(Session.Replacement)}]",
        };

        private readonly Option<string?> screen = new Option<string?>("--screen")
        {
            Description = $"Steady-state steps pre-screened by the preference model: K candidates per offspring, or off [default: {SessionOptions.ScreenName(Session.Screen)}]",
        };

        private readonly Option<string?> lookAlikeMeasure = new Option<string?>("--look-alike-measure")
        {
            Description = $"How steady-state sessions' look check calls two tiles the same picture: tile or local [default: {LookAlikeMeasures.Name(Session.LookAlike)}]",
        };

        private readonly Option<bool> jitter = new Option<bool>("--jitter")
        {
            Description = "Steady-state sessions add the jitter of every unlocked constant at once to their mutation mix (default: off)",
        };

        private readonly Option<int?> likeOffspring = new Option<int?>("--like-offspring")
        {
            Description = "Offspring of the user's \"more like this\" steps (default: population size - 2)",
        };

        /// <summary>The options; with <paramref name="severalNoises"/>, <c>--noise</c> takes several levels (default 0 and 0.03).</summary>
        public SimulateUserOptions(bool severalNoises)
        {
            replace.AcceptOnlyFromAmong("random", "worst");
            lookAlikeMeasure.AcceptOnlyFromAmong("tile", "local");
            if (severalNoises)
                noises = new Option<double[]>("--noise")
                {
                    Description = NoiseHelp + "; several levels are run in turn (default: 0 0.03)", AllowMultipleArgumentsPerToken = true, DefaultValueFactory = _ => SuiteNoises,
                };
            else noise = new Option<double>("--noise") { Description = NoiseHelp, DefaultValueFactory = _ => 0 };
        }

        /// <summary>The noise levels given.</summary>
        public IReadOnlyList<double> Noises(ParseResult result) => noises != null ? result.GetValue(noises)! : new[] { result.GetValue(noise!) };

        private readonly Option<double> refineWithin = new Option<double>("--refine-within")
        {
            Description = "Refine the closest tile's constants when it is within this distance of the target and not yet within the threshold, once per tile (0: never, the default; simulate: a distance, 0.15 is its save distance; simulate-suite: a fraction of the seed's own distance, as --threshold, 0.75 is its save distance)",
            DefaultValueFactory = _ => 0,
        };

        private static Option<double> Seconds(string name, string description, double value) => new Option<double>(name) { Description = description, DefaultValueFactory = _ => value };

        /// <summary>The options, to add to a command.</summary>
        public IEnumerable<Option> All => new Option[] { (Option?)noise ?? noises!, noiseRng, refineWithin, pointing, pressing, thinking, newTile, seenTile, likeMargin, replace, likeOffspring, screen, lookAlikeMeasure, jitter };

        /// <summary>
        /// The steady-state sessions' options these options set, each left at the session's default unless given: the
        /// replacement rule, the offspring of a "more like this", the pre-screen, the look-alike measure and the jitter.
        /// </summary>
        public void ApplySession(ParseResult result, SteadyOptions steady)
        {
            if (result.GetValue(replace) is string rule) steady.Replacement = ReplacementRules.FromName(rule) ?? steady.Replacement;
            if (result.GetValue(likeOffspring) is int offspring) steady.LikeOffspring = offspring;
            if (result.GetValue(screen) is string k) steady.Screen = SessionOptions.ParseScreen(k);
            if (result.GetValue(lookAlikeMeasure) is string measure) steady.LookAlike = LookAlikeMeasures.FromName(measure) ?? steady.LookAlike;
            if (result.GetValue(jitter)) steady.JitterConstants = true;
        }

        /// <summary>
        /// Sets <paramref name="rule"/>'s noise to <paramref name="level"/> (the first level given when null), its
        /// generator seeded with <paramref name="rng"/> unless --noise-rng is given, and its time from <paramref name="result"/>.
        /// </summary>
        public void Apply(ParseResult result, UserRule rule, int rng, double? level = null)
        {
            rule.Noise = level ?? Noises(result)[0];
            rule.NoiseSeed = result.GetValue(noiseRng) ?? rng;
            rule.LikeMargin = ParseLikeMargin(result.GetValue(likeMargin));
            rule.RefineWithin = result.GetValue(refineWithin);
            rule.Time = new UserTime
            {
                Pointing = result.GetValue(pointing), Pressing = result.GetValue(pressing), Thinking = result.GetValue(thinking),
                NewTile = result.GetValue(newTile), SeenTile = result.GetValue(seenTile),
            };
        }

        /// <summary>A <c>--like-margin</c> value: a distance, off (null), or the user's default when not given.</summary>
        private static double? ParseLikeMargin(string? text)
        {
            if (text == null) return UserRule.DefaultLikeMargin;
            if (text == "off") return null;
            if (double.TryParse(text, System.Globalization.NumberStyles.Float, System.Globalization.CultureInfo.InvariantCulture, out double margin)) return margin;
            throw new EvolutionException($"--like-margin {text}: expected a distance (above 0, at most 1) or off");
        }

        /// <summary>The time constants as JSON, printed with every result.</summary>
        public static JObject Json(UserTime time) => new JObject
        {
            ["pointing"] = time.Pointing, ["pressing"] = time.Pressing, ["thinking"] = time.Thinking, ["newTile"] = time.NewTile, ["seenTile"] = time.SeenTile,
        };
    }
}
