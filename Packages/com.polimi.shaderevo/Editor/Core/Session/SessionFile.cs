#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// The population file (<c>population.json</c>): settings, the random generator's state, the step
    /// counter, the members, every individual's record and the undo snapshots. Written with no
    /// timestamps or absolute paths, so the same seed and commands give the same bytes.
    /// </summary>
    public static class SessionFile
    {
        /// <summary>The value of the <c>format</c> member.</summary>
        public const string Format = "ShaderEvo session";

        /// <summary>The layout version this code writes. Versions 1 (no block locks, no step log) and 2 (no preview check settings) are read too.</summary>
        public const int Version = 3;

        /// <summary>The file's text.</summary>
        public static string Write(SessionState state)
        {
            var population = state.Population;
            var root = new JsonObject()
                .Set("format", new JsonString(Format))
                .Set("version", JsonNumber.FromInteger(Version))
                .Set("settings", WriteSettings(state.Settings))
                .Set("rng", new JsonString(state.Random.State))
                .Set("step", JsonNumber.FromInteger(population.Step))
                .Set("nextId", JsonNumber.FromInteger(population.NextId))
                .Set("members", JsonArray.OfIntegers(population.Members.Select(m => m.Id)));
            var records = new JsonArray();
            foreach (var record in population.Records)
                records.Add(new JsonObject()
                    .Set("id", JsonNumber.FromInteger(record.Id))
                    .Set("parents", JsonArray.OfIntegers(record.Parents))
                    .Set("born", JsonNumber.FromInteger(record.Born))
                    .Set("operations", JsonArray.OfStrings(record.Operations))
                    .Set("ups", JsonNumber.FromInteger(record.Ups))
                    .Set("downs", JsonNumber.FromInteger(record.Downs))
                    .Set("savedTo", JsonArray.OfStrings(record.SavedTo)));
            root.Set("individuals", records);
            var undo = new JsonArray();
            foreach (var snapshot in state.Undo)
            {
                var votes = new JsonArray();
                foreach (var id in snapshot.Members)
                    votes.Add(new JsonObject().Set("id", JsonNumber.FromInteger(id))
                        .Set("ups", JsonNumber.FromInteger(snapshot.Votes[id].Ups)).Set("downs", JsonNumber.FromInteger(snapshot.Votes[id].Downs)));
                undo.Add(new JsonObject().Set("step", JsonNumber.FromInteger(snapshot.Step)).Set("members", JsonArray.OfIntegers(snapshot.Members)).Set("votes", votes));
            }
            root.Set("undo", undo);
            var steps = new JsonArray();
            foreach (var step in state.Steps)
                steps.Add(new JsonObject()
                    .Set("step", JsonNumber.FromInteger(step.Step))
                    .Set("parents", JsonArray.OfIntegers(step.Parents))
                    .Set("selection", new JsonString(step.Step == 0 ? "start" : step.ChosenByUser ? "user" : "tournament"))
                    .Set("added", JsonArray.OfIntegers(step.Added))
                    .Set("removed", JsonArray.OfIntegers(step.Removed))
                    .Set("discarded", JsonArray.OfStrings(step.Discarded)));
            root.Set("steps", steps);
            return JsonPrinter.Print(root, 0, "\n") + "\n";
        }

        /// <summary>The settings as JSON (also printed by <c>shaderevo list --json</c>).</summary>
        public static JsonObject WriteSettings(EvolutionSettings settings) => new JsonObject()
            .Set("populationSize", JsonNumber.FromInteger(settings.PopulationSize))
            .Set("offspringPerStep", JsonNumber.FromInteger(settings.OffspringPerStep))
            .Set("mutationsPerOffspring", JsonNumber.FromInteger(settings.MutationsPerOffspring))
            .Set("strength", new JsonString(StrengthPolicy.Name(settings.Strength)))
            .Set("expansion", JsonLiteral.FromBoolean(settings.Expansion))
            .Set("expansionProbability", JsonNumber.FromDouble(settings.ExpansionProbability))
            .Set("tournamentSize", JsonNumber.FromInteger(settings.TournamentSize))
            .Set("locks", JsonArray.OfStrings(settings.Locks))
            .Set("lookCheck", JsonLiteral.FromBoolean(settings.LookCheck))
            .Set("lookAlikeDistance", JsonNumber.FromDouble(settings.LookAlikeDistance))
            .Set("flatSpread", JsonNumber.FromDouble(settings.FlatSpread))
            .Set("start", new JsonString(settings.Start == StartMode.Random ? "random" : "seeded"))
            .Set("lit", JsonLiteral.FromBoolean(settings.Lit))
            .Set("pipeline", new JsonString(RenderPipelineNames.Key(settings.Pipeline)))
            .Set("rngSeed", JsonNumber.FromInteger(settings.RngSeed));

        /// <summary>The state in <paramref name="text"/>; a located <see cref="EvolutionException"/> when it is not a session file of this version.</summary>
        public static SessionState Read(string text, string path)
        {
            JsonNode parsed;
            try
            {
                parsed = JsonParser.ParseValue(new JsonSource(text, path), 0, text.Length, "a ShaderEvo session file");
            }
            catch (ShaderGraphFormatException e)
            {
                throw new EvolutionException($"{path} is damaged: {e.Message}", e);
            }
            var reader = new Reader(path);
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
                var operations = reader.Array(json, "operations", where).Items.Select((o, j) => reader.StringValue(o, $"{where}.operations[{j}]")).ToList();
                var individual = new Individual(id, null, parents, operations, (int)reader.Integer(json, "born", where))
                {
                    Ups = (int)reader.Integer(json, "ups", where),
                    Downs = (int)reader.Integer(json, "downs", where),
                };
                var saved = reader.Array(json, "savedTo", where);
                for (int j = 0; j < saved.Count; j++) individual.AddSavedTo(reader.StringValue(saved[j], $"{where}.savedTo[{j}]"));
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
                    if (selection != "start" && selection != "user" && selection != "tournament")
                        throw reader.Fail(where + ".selection", $"expected start, user or tournament, found {selection}");
                    steps.Add(new StepOutcome((int)reader.Integer(json, "step", where), Integers(reader, json, "parents", where), selection == "user",
                        Integers(reader, json, "added", where), Integers(reader, json, "removed", where),
                        reader.Array(json, "discarded", where).Items.Select((d, j) => reader.StringValue(d, $"{where}.discarded[{j}]")).ToList()));
                }
            }
            var problems = settings.Problems();
            if (problems.Count > 0) throw reader.Fail("settings", string.Join("; ", problems));
            return new SessionState(settings, random, population, undo, steps);
        }

        private static List<int> Integers(Reader reader, JsonObject json, string name, string where) =>
            reader.Array(json, name, where).Items.Select((p, j) => (int)reader.Integer(p, $"{where}.{name}[{j}]")).ToList();

        private static EvolutionSettings ReadSettings(Reader reader, JsonObject json, long version) => new EvolutionSettings
        {
            Locks = version < 2 ? System.Array.Empty<string>()
                : (IReadOnlyList<string>)reader.Array(json, "locks", "settings").Items.Select((l, j) => reader.StringValue(l, $"settings.locks[{j}]")).ToList(),
            PopulationSize = (int)reader.Integer(json, "populationSize", "settings"),
            OffspringPerStep = (int)reader.Integer(json, "offspringPerStep", "settings"),
            MutationsPerOffspring = (int)reader.Integer(json, "mutationsPerOffspring", "settings"),
            Strength = reader.String(json, "strength", "settings") is var strength && StrengthPolicy.FromName(strength) is MutationStrength known
                ? known : throw reader.Fail("settings.strength", $"expected low, medium or high, found {strength}"),
            Expansion = reader.Boolean(json, "expansion", "settings"),
            ExpansionProbability = reader.Number(json, "expansionProbability", "settings"),
            TournamentSize = (int)reader.Integer(json, "tournamentSize", "settings"),
            Start = reader.String(json, "start", "settings") switch
            {
                "seeded" => StartMode.Seeded,
                "random" => StartMode.Random,
                var other => throw reader.Fail("settings.start", $"expected seeded or random, found {other}"),
            },
            Lit = reader.Boolean(json, "lit", "settings"),
            Pipeline = reader.String(json, "pipeline", "settings") is var pipeline && RenderPipelineNames.FromKey(pipeline) is RenderPipeline target
                ? target : throw reader.Fail("settings.pipeline", $"expected urp, hdrp or builtin, found {pipeline}"),
            RngSeed = (int)reader.Integer(json, "rngSeed", "settings"),
            // Sessions from before the preview check keep breeding as they did.
            LookCheck = version >= 3 && reader.Boolean(json, "lookCheck", "settings"),
            LookAlikeDistance = version >= 3 ? reader.Number(json, "lookAlikeDistance", "settings") : new EvolutionSettings().LookAlikeDistance,
            FlatSpread = version >= 3 ? reader.Number(json, "flatSpread", "settings") : new EvolutionSettings().FlatSpread,
        };

        private static List<int> Ids(Reader reader, JsonArray list, string where, Population population)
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

        /// <summary>Reads members with errors that name the file, the member's path and its line.</summary>
        private sealed class Reader
        {
            private readonly string path;

            public Reader(string path) => this.path = path;

            public EvolutionException Fail(string member, string problem) => new EvolutionException($"{path}: {member}: {problem}");

            private EvolutionException Fail(JsonNode? node, string member, string problem) =>
                node == null ? Fail(member, problem) : new EvolutionException(node.Error($"{member}: {problem}").Message);

            public JsonObject Object(JsonNode? node, string member) =>
                node as JsonObject ?? throw Fail(node, member, $"expected an object, found {Describe(node)}");

            public JsonArray Array(JsonObject json, string name, string? owner = null) =>
                json[name] as JsonArray ?? throw Fail(json[name] ?? json, Name(owner, name), $"expected an array, found {Describe(json[name])}");

            public string String(JsonObject json, string name, string? owner = null) => StringValue(json[name] ?? json, Name(owner, name), json[name] == null);

            public string StringValue(JsonNode? node, string member, bool missing = false) =>
                !missing && node is JsonString text ? text.Value : throw Fail(node, member, $"expected a string, found {(missing ? "nothing" : Describe(node))}");

            public long Integer(JsonObject json, string name, string? owner = null) =>
                json[name] == null ? throw Fail(json, Name(owner, name), "expected an integer, found nothing") : Integer(json[name], Name(owner, name));

            public long Integer(JsonNode? node, string member) =>
                node is JsonNumber number && number.TryToInt64(out long value) && value >= int.MinValue && value <= int.MaxValue
                    ? value : throw Fail(node, member, $"expected an integer, found {Describe(node)}");

            public double Number(JsonObject json, string name, string owner) =>
                json[name] is JsonNumber number ? number.ToDouble() : throw Fail(json[name] ?? json, Name(owner, name), $"expected a number, found {Describe(json[name])}");

            public bool Boolean(JsonObject json, string name, string owner) => json[name]?.Kind switch
            {
                JsonKind.True => true,
                JsonKind.False => false,
                _ => throw Fail(json[name] ?? json, Name(owner, name), $"expected true or false, found {Describe(json[name])}"),
            };

            private static string Name(string? owner, string name) => owner == null ? name : owner + "." + name;

            private static string Describe(JsonNode? node) =>
                node == null ? "nothing" : node is JsonNumber number ? "the number " + number.Lexeme : node.KindName;
        }
    }
}
