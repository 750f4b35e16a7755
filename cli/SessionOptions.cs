using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Genome;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// The evolution settings as options, shared by <c>init</c> (where they set the session's settings)
    /// and <c>breed</c> (where they override them for one step); an option not given changes nothing.
    /// </summary>
    internal sealed class SessionOptions
    {
        public Option<int?> Population { get; } = new Option<int?>("--population") { Description = "Population size (default 12)" };
        public Option<int?> Rng { get; } = new Option<int?>("--rng") { Description = "Seed of the session's random generator (default 1)" };
        public Option<string?> Strength { get; } = new Option<string?>("--strength") { Description = "Mutation strength: low, medium (default; low in baseline mode) or high" };
        public Option<int?> Mutations { get; } = new Option<int?>("--mutations") { Description = "Mutations per offspring (default 2; in baseline mode per blank graph, a child of parents gets at most one)" };
        public Option<int?> Offspring { get; } = new Option<int?>("--offspring") { Description = "Offspring per step (default 2)" };
        public Option<double?> Expand { get; } = new Option<double?>("--expand") { Description = "Graph expansion on, with this probability (0 to 1; default on at 0.5)" };
        public Option<bool> NoExpand { get; } = new Option<bool>("--no-expand") { Description = "Graph expansion off" };
        public Option<int?> Tournament { get; } = new Option<int?>("--tournament") { Description = "Tournament size (default 3)" };
        public Option<string?> LookCheck { get; } = new Option<string?>("--look-check")
        {
            Description = "on (default) or off: breed again offspring whose software preview shows nothing, one flat colour, or the same picture as a parent, sibling or member",
        };
        public Option<double?> LookAlike { get; } = new Option<double?>("--look-alike") { Description = "Preview distance below which two tiles look alike (0 to 1; default 0.01)" };
        public Option<string?> LookAlikeMeasure { get; } = new Option<string?>("--look-alike-measure")
        {
            Description = "How the look check calls two tiles the same picture: local (default: no 8x8 patch differs by --local-look-alike ΔE or more) or tile (the whole tile's distance under --look-alike)",
        };
        public Option<double?> LocalLookAlike { get; } = new Option<double?>("--local-look-alike") { Description = "With --look-alike-measure local: the largest local change, in mean ΔE over an 8x8 patch, below which two tiles look alike (default 8)" };
        public Option<string?> Replace { get; } = new Option<string?>("--replace")
        {
            Description = "Who leaves to make room for offspring: random (default) unsaved non-parents, or worst: the lowest-scored first, never the best-scored member",
        };
        public Option<int?> LikeOffspring { get; } = new Option<int?>("--like-offspring") { Description = "Offspring of a \"more like this\" step (breed --like; default: population size - 2, fewer when fewer members may leave)" };
        public Option<string?> Screen { get; } = new Option<string?>("--screen")
        {
            Description = $"K (2 to 16; default {SteadyOptions.DefaultScreen}) or off: breed K candidates per offspring and show those the preference model, fitted to the votes, ranks best (while it predicts the latest votes well)",
        };
        public Option<string?> Jitter { get; } = new Option<string?>("--jitter")
        {
            Description = "on or off (default): add to the mutation mix a jitter of every unlocked constant at once, its step adapted to the votes (larger after a thumbs up on a jittered offspring, smaller after a down)"
        };
        public Option<string?> Lock { get; } = new Option<string?>("--lock")
        {
            Description = "Blocks whose inputs must not change, as shaderevo info names them (BaseColor,NormalTS), or none; kept in the session's settings",
        };

        public SessionOptions()
        {
            Strength.AcceptOnlyFromAmong("low", "medium", "high");
            LookCheck.AcceptOnlyFromAmong("on", "off");
            LookAlikeMeasure.AcceptOnlyFromAmong("tile", "local");
            Replace.AcceptOnlyFromAmong("random", "worst");
            Jitter.AcceptOnlyFromAmong("on", "off");
        }

        /// <summary>The options a step may override (all but the population size and the seed).</summary>
        public IEnumerable<Option> StepOptions => new Option[] { Strength, Mutations, Offspring, Expand, NoExpand, Tournament, LookCheck, LookAlike, LookAlikeMeasure, LocalLookAlike, LikeOffspring, Screen, Jitter };

        /// <summary>Every option, for <c>init</c>.</summary>
        public IEnumerable<Option> All => new Option[] { Population, Rng, Strength, Mutations, Offspring, Expand, NoExpand, Tournament, LookCheck, LookAlike, LookAlikeMeasure, LocalLookAlike, Replace, LikeOffspring, Screen, Jitter, Lock };

        /// <summary>Applies the options given in <paramref name="result"/> to <paramref name="settings"/>.</summary>
        public void Apply(ParseResult result, EvolutionSettings settings)
        {
            if (result.GetValue(NoExpand) && result.GetValue(Expand) != null) throw new EvolutionException("give --expand P or --no-expand, not both");
            if (result.GetValue(Population) is int population) settings.PopulationSize = population;
            if (result.GetValue(Rng) is int rng) settings.RngSeed = rng;
            if (result.GetValue(Strength) is string strength) settings.Strength = EvolveOptions.Strength(strength);
            if (result.GetValue(Mutations) is int mutations) settings.MutationsPerOffspring = mutations;
            if (result.GetValue(Offspring) is int offspring) settings.Steady.OffspringPerStep = offspring;
            if (result.GetValue(Expand) is double probability)
            {
                settings.Expansion = true;
                settings.ExpansionProbability = probability;
            }
            if (result.GetValue(NoExpand)) settings.Expansion = false;
            if (result.GetValue(Tournament) is int tournament) settings.Steady.TournamentSize = tournament;
            if (result.GetValue(LookCheck) is string look) settings.Steady.LookCheck = look == "on";
            if (result.GetValue(LookAlike) is double distance) settings.Steady.LookAlikeDistance = distance;
            if (result.GetValue(LookAlikeMeasure) is string measure) settings.Steady.LookAlike = LookAlikeMeasures.FromName(measure) ?? settings.Steady.LookAlike;
            if (result.GetValue(LocalLookAlike) is double local) settings.Steady.LocalLookAlike = local;
            if (result.GetValue(Replace) is string replace) settings.Steady.Replacement = ReplacementRules.FromName(replace) ?? settings.Steady.Replacement;
            if (result.GetValue(LikeOffspring) is int like) settings.Steady.LikeOffspring = like;
            if (result.GetValue(Screen) is string screen)
            {
                settings.Steady.Screen = ParseScreen(screen);
                if (settings.Mode == SessionMode.Baseline && settings.Steady.Screen != null)
                    throw new EvolutionException($"--screen {screen}: the baseline mode has no pre-screen of offspring (the original tool had none)");
            }
            if (result.GetValue(Jitter) is string jitter) settings.Steady.JitterConstants = jitter == "on";
        }

        /// <summary>How <c>--screen</c> spells <paramref name="screen"/>: the candidates per offspring, or off.</summary>
        public static string ScreenName(int? screen) => screen?.ToString(System.Globalization.CultureInfo.InvariantCulture) ?? "off";

        /// <summary>A <c>--screen</c> value: candidates per offspring, or null for off.</summary>
        public static int? ParseScreen(string text)
        {
            if (text == "off") return null;
            if (int.TryParse(text, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out int k)) return k;
            throw new EvolutionException($"--screen {text}: expected a number of candidates per offspring ({SteadyOptions.MinScreen} to {SteadyOptions.MaxScreen}) or off");
        }

        /// <summary>The textures and sub-graphs of the project around <paramref name="path"/> (a graph, or a session's file), images decoded with SkiaSharp.</summary>
        public static Core.Preview.ProjectResources Resources(string path) => new Core.Preview.ProjectResources(path, ImageFiles.Decode);

        /// <summary>Sets the locks given with <c>--lock</c>, if any (the session checks the names against its graphs).</summary>
        public void ApplyLocks(ParseResult result, EvolutionSettings settings)
        {
            if (result.GetValue(Lock) is string locks) settings.Steady.Locks = BlockLocks.Split(locks);
        }

        /// <summary>An id as the user typed it (<c>7</c> or <c>#7</c>).</summary>
        public static int ParseId(string text)
        {
            string digits = text.StartsWith("#", StringComparison.Ordinal) ? text.Substring(1) : text;
            if (!int.TryParse(digits, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out int id) || id < 1)
                throw new EvolutionException($"'{text}' is not an individual id (ids are whole numbers from 1, as shaderevo list shows them)");
            return id;
        }

        /// <summary>Runs a command body, turning every expected failure into one "error:" line and exit code 1.</summary>
        public static int Guard(Func<int> body)
        {
            try
            {
                return body();
            }
            catch (EvolutionException e)
            {
                Console.Error.WriteLine("error: " + e.Message);
            }
            catch (ShaderGraphFormatException e)
            {
                Console.Error.WriteLine("error: " + e.Message);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException || e is InvalidDataException)
            {
                // ArgumentException and NotSupportedException are what the file system says of a path it cannot take
                // (empty, bad characters); InvalidDataException is a mesh file's located error.
                Console.Error.WriteLine("error: " + e.Message);
            }
            return 1;
        }
    }
}
