using System.Collections.Generic;
using System.CommandLine;
using System.CommandLine.Parsing;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core.Simulation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>The simulated user's options <c>simulate</c> and <c>simulate-suite</c> share: its noise and the constants of its modelled time.</summary>
    internal sealed class SimulateUserOptions
    {
        private static readonly UserTime Defaults = new UserTime();

        private readonly Option<double> noise = new Option<double>("--noise") { Description = "Bradley–Terry temperature of the user's ranking, in units of distance (0: exact; 0.03 misranks near ties)", DefaultValueFactory = _ => 0 };
        private readonly Option<int?> noiseRng = new Option<int?>("--noise-rng") { Description = "Seed of the noise's own random generator (default: the session's --rng)" };
        private readonly Option<double> pointing = Seconds("--time-pointing", "Seconds to point at a tile or button (keystroke-level model's P)", Defaults.Pointing);
        private readonly Option<double> pressing = Seconds("--time-pressing", "Seconds to press it (B)", Defaults.Pressing);
        private readonly Option<double> thinking = Seconds("--time-thinking", "Seconds of thinking per screen (M)", Defaults.Thinking);
        private readonly Option<double> newTile = Seconds("--time-new-tile", "Seconds to inspect a tile not seen before", Defaults.NewTile);
        private readonly Option<double> seenTile = Seconds("--time-seen-tile", "Seconds to glance at a tile seen before", Defaults.SeenTile);

        private readonly Option<double> refineWithin = new Option<double>("--refine-within")
        {
            Description = "Refine the closest tile's constants when it is within this distance of the target and not yet within the threshold, once per tile (0: never, the default; simulate: a distance, 0.15 is its save distance; simulate-suite: a fraction of the seed's own distance, as --threshold, 0.75 is its save distance)",
            DefaultValueFactory = _ => 0,
        };

        private static Option<double> Seconds(string name, string description, double value) => new Option<double>(name) { Description = description, DefaultValueFactory = _ => value };

        /// <summary>The options, to add to a command.</summary>
        public IEnumerable<Option> All => new Option[] { noise, noiseRng, refineWithin, pointing, pressing, thinking, newTile, seenTile };

        /// <summary>Sets <paramref name="rule"/>'s noise (its generator seeded with <paramref name="rng"/> unless --noise-rng is given) and time from <paramref name="result"/>.</summary>
        public void Apply(ParseResult result, UserRule rule, int rng)
        {
            rule.Noise = result.GetValue(noise);
            rule.NoiseSeed = result.GetValue(noiseRng) ?? rng;
            rule.RefineWithin = result.GetValue(refineWithin);
            rule.Time = new UserTime
            {
                Pointing = result.GetValue(pointing), Pressing = result.GetValue(pressing), Thinking = result.GetValue(thinking),
                NewTile = result.GetValue(newTile), SeenTile = result.GetValue(seenTile),
            };
        }

        /// <summary>The time constants as JSON, printed with every result.</summary>
        public static JObject Json(UserTime time) => new JObject
        {
            ["pointing"] = time.Pointing, ["pressing"] = time.Pressing, ["thinking"] = time.Thinking, ["newTile"] = time.NewTile, ["seenTile"] = time.SeenTile,
        };
    }
}
