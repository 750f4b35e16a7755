#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Refine;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// The population file (<c>population.json</c>): its revision (how many commits made it), settings (the mode among them), the random generator's
    /// state, the step counter, the members, every individual's record, the undo snapshots, the step log
    /// and, in the baseline mode, every individual's constant ranges. Written with no
    /// timestamps or absolute paths, so the same seed and commands give the same bytes. Plain JSON,
    /// so Newtonsoft reads and writes it (in <see cref="PlainJson"/>'s layout); only Shader Graph
    /// files need the lossless model, whose point is keeping a file's exact text.
    /// </summary>
    public static class SessionFile
    {
        /// <summary>The value of the <c>format</c> member.</summary>
        public const string Format = "ShaderEvo session";

        /// <summary>
        /// The layout version this code writes. Versions 1 (no block locks, no step log), 2 (no preview check
        /// settings), 3 (no mode, so steady, and no constant ranges) and 4 (no revision, so 0) are read too.
        /// </summary>
        public const int Version = 5;

        /// <summary>The file's text.</summary>
        public static string Write(SessionState state)
        {
            var population = state.Population;
            var root = new JObject
            {
                ["format"] = Format,
                ["version"] = Version,
                ["revision"] = state.Revision,
                ["settings"] = WriteSettings(state.Settings),
                ["rng"] = state.Random.State,
                ["step"] = population.Step,
                ["nextId"] = population.NextId,
                ["members"] = new JArray(population.Members.Select(m => m.Id)),
                ["individuals"] = new JArray(population.Records.Select(WriteRecord)),
                ["undo"] = new JArray(state.Undo.Select(snapshot => new JObject
                {
                    ["step"] = snapshot.Step,
                    ["members"] = new JArray(snapshot.Members),
                    ["votes"] = new JArray(snapshot.Members.Select(id => new JObject
                    {
                        ["id"] = id,
                        ["ups"] = snapshot.Votes[id].Ups,
                        ["downs"] = snapshot.Votes[id].Downs,
                    })),
                })),
                ["steps"] = new JArray(state.Steps.Select(step => new JObject
                {
                    ["step"] = step.Step,
                    ["parents"] = new JArray(step.Parents),
                    ["selection"] = step.Step == 0 ? "start" : step.Liked ? "like" : step.ChosenByUser ? "user" : "tournament",
                    ["added"] = new JArray(step.Added),
                    ["removed"] = new JArray(step.Removed),
                    ["discarded"] = new JArray(step.Discarded.Select(d => d.ToString())),
                })),
                ["ranges"] = new JArray(population.Records.Where(r => r.Genes != null).Select(record => new JObject
                {
                    ["id"] = record.Id,
                    ["constants"] = new JArray(record.Genes!.Places.Select(place => new JObject
                    {
                        ["place"] = place,
                        ["bounds"] = new JArray(record.Genes.RangeOf(place)!.SelectMany(r => new[] { PlainJson.Number(r.Low), PlainJson.Number(r.High) })),
                    })),
                })),
            };
            // Only while a refine is open: other sessions keep the bytes they had, and older ShaderEvo reads them.
            if (state.Refine != null) root["refine"] = WriteRefine(state.Refine);
            return PlainJson.Print(root) + "\n";
        }

        private static JObject WriteRecord(Individual record)
        {
            var json = new JObject
            {
                ["id"] = record.Id,
                ["parents"] = new JArray(record.Parents),
                ["born"] = record.Born,
                ["operations"] = new JArray(record.Operations),
                ["ups"] = record.Ups,
                ["downs"] = record.Downs,
                ["savedTo"] = new JArray(record.SavedTo),
            };
            // Optional, so files without saves read as before and older ShaderEvos read this one.
            if (record.SavedAt.Count > 0) json["savedAt"] = new JArray(record.SavedAt);
            return json;
        }

        /// <summary>The settings as JSON (also printed by <c>shaderevo list --json</c>).</summary>
        public static JObject WriteSettings(EvolutionSettings settings)
        {
            var json = new JObject
            {
                ["mode"] = ModeName(settings.Mode),
                ["populationSize"] = settings.PopulationSize,
                ["offspringPerStep"] = settings.Steady.OffspringPerStep,
                ["mutationsPerOffspring"] = settings.MutationsPerOffspring,
                ["strength"] = StrengthPolicy.Name(settings.Strength),
                ["expansion"] = settings.Expansion,
                ["expansionProbability"] = PlainJson.Number(settings.ExpansionProbability),
                ["tournamentSize"] = settings.Steady.TournamentSize,
                ["locks"] = new JArray(settings.Steady.Locks),
                ["lookCheck"] = settings.Steady.LookCheck,
                ["lookAlikeDistance"] = PlainJson.Number(settings.Steady.LookAlikeDistance),
                ["flatSpread"] = PlainJson.Number(settings.Steady.FlatSpread),
                ["start"] = settings.Start == StartMode.Random ? "random" : "seeded",
                ["lit"] = settings.Shading == ShadingModel.Lit,
                ["pipeline"] = RenderPipelineNames.Key(settings.Pipeline),
                ["rngSeed"] = settings.RngSeed,
            };
            // Written only when not what a file without them means (as before they existed): random replacement, the
            // population's like offspring, the tile distance, no screen, no jitter. Such a session keeps the bytes it had.
            var steady = settings.Steady;
            if (steady.Replacement != ReplacementRule.Random) json["replacement"] = ReplacementRules.Name(steady.Replacement);
            if (steady.LikeOffspring is int like) json["likeOffspring"] = like;
            if (steady.LookAlike != LookAlikeMeasure.TileDistance) json["lookAlikeMeasure"] = LookAlikeMeasures.Name(steady.LookAlike);
            if (steady.LocalLookAlike != new SteadyOptions().LocalLookAlike) json["localLookAlike"] = PlainJson.Number(steady.LocalLookAlike);
            if (settings.ScreenInEffect is int k) json["screen"] = k;
            if (steady.JitterConstants) json["jitterConstants"] = true;
            return json;
        }

        /// <summary>The state in <paramref name="text"/>; a located <see cref="EvolutionException"/> when it is not a session file of this version.</summary>
        public static SessionState Read(string text, string path)
        {
            var reader = new SessionFileReader(path);
            var parsed = reader.Parse(text);
            var root = reader.Object(parsed, "the file");
            if (reader.String(root, "format") != Format) throw reader.Fail("format", $"expected \"{Format}\"");
            long version = reader.Integer(root, "version");
            if (version < 1 || version > Version) throw reader.Fail("version", $"expected 1 to {Version} (the versions this ShaderEvo reads), found {version}");
            var settings = ReadSettings(reader, reader.Object(root["settings"], "settings"), version);
            var random = SessionRandom.FromState(reader.String(root, "rng")) ?? throw reader.Fail("rng", "expected 64 hexadecimal digits, not all zero");
            var population = new Population((int)reader.Integer(root, "step"), (int)reader.Integer(root, "nextId"));
            var records = reader.Array(root, "individuals");
            for (int i = 0; i < records.Count; i++)
            {
                string where = $"individuals[{i}]";
                var json = reader.Object(records[i], where);
                int id = (int)reader.Integer(json, "id", where);
                if (id < 1 || population.Record(id) != null) throw reader.Fail(where + ".id", $"expected a new id of at least 1, found {id}");
                var parents = Integers(reader, json, "parents", where);
                var operations = reader.Array(json, "operations", where).Select((o, j) => reader.StringValue(o, $"{where}.operations[{j}]")).ToList();
                var individual = new Individual(id, null, parents, operations, (int)reader.Integer(json, "born", where))
                {
                    Ups = (int)reader.Integer(json, "ups", where),
                    Downs = (int)reader.Integer(json, "downs", where),
                };
                var saved = reader.Array(json, "savedTo", where);
                for (int j = 0; j < saved.Count; j++) individual.AddSavedTo(reader.StringValue(saved[j], $"{where}.savedTo[{j}]"));
                if (json.ContainsKey("savedAt"))
                    foreach (int step in Integers(reader, json, "savedAt", where)) individual.AddSavedAt(step);
                population.AddRecord(individual);
            }
            population.SetMembers(Ids(reader, reader.Array(root, "members"), "members", population));
            var undo = new List<UndoSnapshot>();
            var snapshots = reader.Array(root, "undo");
            for (int i = 0; i < snapshots.Count; i++)
            {
                string where = $"undo[{i}]";
                var json = reader.Object(snapshots[i], where);
                var members = Ids(reader, reader.Array(json, "members", where), where + ".members", population);
                var votes = new Dictionary<int, (int, int)>();
                var voteList = reader.Array(json, "votes", where);
                for (int j = 0; j < voteList.Count; j++)
                {
                    var vote = reader.Object(voteList[j], $"{where}.votes[{j}]");
                    votes[(int)reader.Integer(vote, "id", $"{where}.votes[{j}]")] = ((int)reader.Integer(vote, "ups", $"{where}.votes[{j}]"), (int)reader.Integer(vote, "downs", $"{where}.votes[{j}]"));
                }
                foreach (var id in members)
                    if (!votes.ContainsKey(id)) throw reader.Fail(where + ".votes", $"expected the votes of #{id}");
                undo.Add(new UndoSnapshot((int)reader.Integer(json, "step", where), members, votes));
            }
            var steps = new List<StepOutcome>();
            if (version >= 2)
            {
                var list = reader.Array(root, "steps");
                for (int i = 0; i < list.Count; i++)
                {
                    string where = $"steps[{i}]";
                    var json = reader.Object(list[i], where);
                    string selection = reader.String(json, "selection", where);
                    if (selection != "start" && selection != "user" && selection != "tournament" && selection != "like")
                        throw reader.Fail(where + ".selection", $"expected start, user, tournament or like, found {selection}");
                    steps.Add(new StepOutcome((int)reader.Integer(json, "step", where), Integers(reader, json, "parents", where), selection == "user" || selection == "like",
                        Integers(reader, json, "added", where), Integers(reader, json, "removed", where),
                        reader.Array(json, "discarded", where).Select((d, j) => DiscardedAttempt.Parse(reader.StringValue(d, $"{where}.discarded[{j}]"))
                            ?? throw reader.Fail($"{where}.discarded[{j}]", "expected an attempt and why it was discarded (\"offspring 1 of #3: a copy of parent #3\")")).ToList(),
                        selection == "like"));
                }
            }
            if (version >= 4) ReadRanges(reader, root, population);
            var scheme = BreedingSchemes.For(settings.Mode, NodeCatalog.Default, null, System.Array.Empty<GraphDocument>);
            if (scheme.KeepsRanges)
                foreach (var member in population.Members)
                    if (member.Genes == null) throw reader.Fail("ranges", $"expected the constant ranges of member #{member.Id} (a {ModeName(settings.Mode)} session keeps every member's)");
            var problems = scheme.Problems(settings);
            if (problems.Count > 0) throw reader.Fail("settings", string.Join("; ", problems));
            var refine = root["refine"] == null ? null : ReadRefine(reader, reader.Object(root["refine"], "refine"), population);
            return new SessionState(settings, random, population, undo, steps) { Revision = ReadRevision(reader, root, version), Refine = refine };
        }

        /// <summary>The revision of the population file whose text is <paramref name="text"/> (read at a commit, to see whether another writer committed since).</summary>
        public static long Revision(string text, string path) => Revision(new StringReader(text), path, () => text);

        /// <summary>
        /// The revision of the population file <paramref name="text"/> reads: from its head, where <see cref="Write"/> puts
        /// the version and the revision, without reading the rest (the file grows with every record, and every action
        /// asks this twice). A head that is not as written is read whole (<paramref name="whole"/>), for a located error.
        /// </summary>
        internal static long Revision(TextReader text, string path, Func<string> whole)
        {
            long? version = null, revision = null;
            try
            {
                using var json = new JsonTextReader(text) { CloseInput = false, DateParseHandling = DateParseHandling.None };
                while ((version == null || (version >= 5 && revision == null)) && json.Read())
                {
                    if (json.Depth != 1 || json.TokenType != JsonToken.PropertyName) continue;
                    string name = (string)json.Value!;
                    if (name != "version" && name != "revision")
                    {
                        json.Skip();
                        continue;
                    }
                    if (!json.Read() || !(json.Value is long number)) break;
                    if (name == "version") version = number;
                    else revision = number;
                }
            }
            catch (JsonReaderException)
            {
            }
            if (version < 5) return 0;
            if (version != null && revision >= 0) return revision.Value;
            var reader = new SessionFileReader(path);
            var root = reader.Object(reader.Parse(whole()), "the file");
            return ReadRevision(reader, root, reader.Integer(root, "version"));
        }

        private static long ReadRevision(SessionFileReader reader, JObject root, long version)
        {
            if (version < 5) return 0;
            long revision = reader.Integer(root, "revision");
            if (revision < 0) throw reader.Fail("revision", $"expected a count of commits, 0 or more, found {revision}");
            return revision;
        }

        private static JObject WriteRefine(RefineState refine) => new JObject
        {
            ["member"] = refine.Member,
            ["seed"] = refine.Seed,
            ["rounds"] = new JArray(refine.Rounds.Select(round =>
            {
                var json = new JObject { ["points"] = new JArray(round.Points.Select(p => new JArray(p.Select(PlainJson.Number)))) };
                if (round.Pick is int pick) json["pick"] = pick;
                return json;
            })),
        };

        private static RefineState ReadRefine(SessionFileReader reader, JObject json, Population population)
        {
            int member = (int)reader.Integer(json, "member", "refine");
            if (population.Member(member) == null) throw reader.Fail("refine.member", $"expected the id of a member, found {member}");
            int seed = (int)reader.Integer(json, "seed", "refine");
            var rounds = new List<RefineRound>();
            var list = reader.Array(json, "rounds", "refine");
            for (int i = 0; i < list.Count; i++)
            {
                string where = $"refine.rounds[{i}]";
                var round = reader.Object(list[i], where);
                var points = reader.Array(round, "points", where).Select((p, j) => p is JArray coordinates
                    ? coordinates.Select((c, k) => reader.NumberValue(c, $"{where}.points[{j}][{k}]")).ToArray()
                    : throw reader.Fail($"{where}.points[{j}]", "expected an array of coordinates")).ToList();
                int? pick = round["pick"] == null ? (int?)null : (int)reader.Integer(round, "pick", where);
                try
                {
                    rounds.Add(new RefineRound(points, pick));
                }
                catch (System.ArgumentException e)
                {
                    throw reader.Fail(where, "expected a strip of points in the unit box and the variant picked: " + e.Message.Split(" (Parameter")[0]);
                }
            }
            try
            {
                return new RefineState(member, seed, rounds);
            }
            catch (System.ArgumentException e)
            {
                throw reader.Fail("refine.rounds", e.Message.Split(" (Parameter")[0]);
            }
        }

        private static string ModeName(SessionMode mode) => BreedingSchemes.Name(mode);

        /// <summary>Gives the recorded individuals their constant ranges.</summary>
        private static void ReadRanges(SessionFileReader reader, JObject root, Population population)
        {
            var ranges = new HashSet<int>();
            var list = reader.Array(root, "ranges");
            for (int i = 0; i < list.Count; i++)
            {
                string where = $"ranges[{i}]";
                var json = reader.Object(list[i], where);
                int id = (int)reader.Integer(json, "id", where);
                if (population.Record(id) == null || !ranges.Add(id))
                    throw reader.Fail(where + ".id", $"expected the id of a recorded individual not listed before, found {id}");
                var constants = reader.Array(json, "constants", where);
                var genes = new List<(string, IReadOnlyList<(double, double)>)>();
                var places = new HashSet<string>(System.StringComparer.Ordinal);
                for (int j = 0; j < constants.Count; j++)
                {
                    string at = $"{where}.constants[{j}]";
                    var constant = reader.Object(constants[j], at);
                    string place = reader.String(constant, "place", at);
                    if (!places.Add(place)) throw reader.Fail(at + ".place", $"{place} is listed twice");
                    var bounds = reader.Array(constant, "bounds", at);
                    if (bounds.Count == 0 || bounds.Count % 2 != 0) throw reader.Fail(at + ".bounds", $"expected low and high of each component, found {bounds.Count} numbers");
                    var range = new List<(double, double)>();
                    for (int k = 0; k < bounds.Count; k += 2)
                    {
                        double low = reader.NumberValue(bounds[k], $"{at}.bounds[{k}]"), high = reader.NumberValue(bounds[k + 1], $"{at}.bounds[{k + 1}]");
                        if (low > high) throw reader.Fail($"{at}.bounds[{k}]", $"expected a low bound no greater than the high one, found {low} and {high}");
                        range.Add((low, high));
                    }
                    genes.Add((place, range));
                }
                population.Record(id)!.Genes = ConstantGenes.FromRanges(genes);
            }
        }

        private static List<int> Integers(SessionFileReader reader, JObject json, string name, string where) =>
            reader.Array(json, name, where).Select((p, j) => (int)reader.Integer(p, $"{where}.{name}[{j}]")).ToList();

        private static EvolutionSettings ReadSettings(SessionFileReader reader, JObject json, long version) => new EvolutionSettings
        {
            // Sessions from before the mode ran the steady state, the only one there was.
            Mode = version < 4 ? SessionMode.Steady
                : reader.String(json, "mode", "settings") is var mode && BreedingSchemes.FromName(mode) is SessionMode knownMode
                    ? knownMode : throw reader.Fail("settings.mode", $"expected steady or baseline, found {mode}"),
            PopulationSize = (int)reader.Integer(json, "populationSize", "settings"),
            MutationsPerOffspring = (int)reader.Integer(json, "mutationsPerOffspring", "settings"),
            Strength = reader.String(json, "strength", "settings") is var strength && StrengthPolicy.FromName(strength) is MutationStrength known
                ? known : throw reader.Fail("settings.strength", $"expected low, medium or high, found {strength}"),
            Expansion = reader.Boolean(json, "expansion", "settings"),
            ExpansionProbability = reader.Number(json, "expansionProbability", "settings"),
            Start = reader.String(json, "start", "settings") switch
            {
                "seeded" => StartMode.Seeded,
                "random" => StartMode.Random,
                var other => throw reader.Fail("settings.start", $"expected seeded or random, found {other}"),
            },
            Shading = reader.Boolean(json, "lit", "settings") ? ShadingModel.Lit : ShadingModel.Unlit,
            Pipeline = reader.String(json, "pipeline", "settings") is var pipeline && RenderPipelineNames.FromKey(pipeline) is RenderPipeline target
                ? target : throw reader.Fail("settings.pipeline", $"expected urp, hdrp or builtin, found {pipeline}"),
            RngSeed = (int)reader.Integer(json, "rngSeed", "settings"),
            Steady =
            {
                Locks = version < 2 ? System.Array.Empty<string>()
                    : (IReadOnlyList<string>)reader.Array(json, "locks", "settings").Select((l, j) => reader.StringValue(l, $"settings.locks[{j}]")).ToList(),
                OffspringPerStep = (int)reader.Integer(json, "offspringPerStep", "settings"),
                TournamentSize = (int)reader.Integer(json, "tournamentSize", "settings"),
                // Sessions from before the preview check keep breeding as they did.
                LookCheck = version >= 3 && reader.Boolean(json, "lookCheck", "settings"),
                LookAlikeDistance = version >= 3 ? reader.Number(json, "lookAlikeDistance", "settings") : new SteadyOptions().LookAlikeDistance,
                FlatSpread = version >= 3 ? reader.Number(json, "flatSpread", "settings") : new SteadyOptions().FlatSpread,
                // Optional: absent in sessions from before they existed, and where a session has what that meant (see WriteSettings).
                Replacement = json["replacement"] == null ? ReplacementRule.Random
                    : ReplacementRules.FromName(reader.String(json, "replacement", "settings")) is ReplacementRule rule
                        ? rule : throw reader.Fail("settings.replacement", $"expected random or worst, found {json["replacement"]}"),
                LikeOffspring = json["likeOffspring"] == null ? (int?)null : (int)reader.Integer(json, "likeOffspring", "settings"),
                LookAlike = json["lookAlikeMeasure"] == null ? LookAlikeMeasure.TileDistance
                    : LookAlikeMeasures.FromName(reader.String(json, "lookAlikeMeasure", "settings")) is LookAlikeMeasure measure
                        ? measure : throw reader.Fail("settings.lookAlikeMeasure", $"expected tile or local, found {json["lookAlikeMeasure"]}"),
                LocalLookAlike = json["localLookAlike"] == null ? new SteadyOptions().LocalLookAlike : reader.Number(json, "localLookAlike", "settings"),
                Screen = json.ContainsKey("screen") ? (int)reader.Integer(json, "screen", "settings") : (int?)null,
                JitterConstants = json["jitterConstants"] != null && reader.Boolean(json, "jitterConstants", "settings"),
            },
        };

        private static List<int> Ids(SessionFileReader reader, JArray list, string where, Population population)
        {
            var ids = new List<int>();
            for (int i = 0; i < list.Count; i++)
            {
                int id = (int)reader.Integer(list[i], $"{where}[{i}]");
                if (population.Record(id) == null) throw reader.Fail($"{where}[{i}]", $"expected the id of a recorded individual, found {id}");
                if (ids.Contains(id)) throw reader.Fail($"{where}[{i}]", $"#{id} is listed twice");
                ids.Add(id);
            }
            return ids;
        }
    }
}
