using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Newtonsoft.Json.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary>
    /// Real corpus files altered inside valid JSON (a value of another kind, an extreme number, a
    /// member removed, a reference or an edge's end pointed elsewhere), each run through every command that reads a
    /// graph, and session files altered the same way or cut short, run through the session commands:
    /// each ends with a result or one clear error line, never an unhandled exception. The
    /// alterations are seeded by their index, so every run tries the same files.
    /// </summary>
    [TestFixture]
    public sealed class FuzzTests
    {
        private const int Files = 2000;

        private const int PopulationFiles = 300;

        private const string PopulationFile = "population.json";

        private string folder = "";

        [SetUp]
        public void MakeFolder()
        {
            folder = Path.Combine(Path.GetTempPath(), "shaderevo-fuzz-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(folder);
        }

        [TearDown]
        public void RemoveFolder() => Directory.Delete(folder, true);

        [Test]
        public void AlteredCorpusFilesGiveAResultOrOneErrorLine()
        {
            // Small graphs of both formats, sub-graphs included, so that thousands of runs stay quick.
            var sources = Corpus.Manifest().Where(r => int.Parse(r.Value["byte_size"]) < 32000)
                .Select(r => r.Key).OrderBy(k => k, StringComparer.Ordinal).ToList();
            Assert.That(sources.Count, Is.GreaterThan(50));
            var tally = new Dictionary<string, int>(StringComparer.Ordinal);
            int breeds = 0;
            for (int index = 0; index < Files; index++)
            {
                var random = new Random(unchecked(index * 7919 + 2026));
                string source = Corpus.PathOf(sources[random.Next(sources.Count)]);
                var document = GraphDocument.Load(source);
                string change = Alter(document, random);
                string where = Path.Combine(folder, index.ToString("D4"));
                Directory.CreateDirectory(where);
                string file = Path.Combine(where, Path.GetFileName(source));
                File.WriteAllText(file, document.ToText());
                string context = $"#{index} {source} ({change})";

                Expect(context, "check", file);
                Expect(context, "info", file);
                Expect(context, "mutate", file, "--count", "1", "--mutations", "1", "--out", Path.Combine(where, "mutate"));
                Expect(context, "cross", file, source, "--out", Path.Combine(where, "cross"));
                Expect(context, "render", file, "-o", Path.Combine(where, "preview.png"), "--size", "8");
                string session = Path.Combine(where, "session");
                // The look check renders every attempt's preview; `render` above already runs the renderer on the
                // altered file, so the session commands skip it and the fuzz test stays within CI's time.
                if (Expect(context, "init", session, "--seed", file, "--population", "4", "--look-check", "off") == 0)
                {
                    Expect(context, "breed", session);
                    breeds++;
                }
                string kind = change.Substring(0, change.IndexOf(':'));
                tally[kind] = tally.TryGetValue(kind, out int n) ? n + 1 : 1;
                Directory.Delete(where, true);
            }
            TestContext.WriteLine($"{Files} altered files ({string.Join(", ", tally.Select(t => $"{t.Value} {t.Key}"))}), {breeds} sessions bred");
            Assert.That(tally.Count, Is.EqualTo(5), "every kind of alteration was tried");
            Assert.That(breeds, Is.GreaterThan(Files / 10), "many altered files are still valid seeds, so init and breed run on them too");
        }

        [Test]
        public void AlteredPopulationFilesGiveAResultOrOneErrorLine()
        {
            // One session with records, votes, a step log and undo snapshots, copied afresh for every alteration.
            string original = Path.Combine(folder, "original");
            Assert.That(CliRunner.Run("init", original, "--seed", Corpus.SeedGraph, "--population", "4", "--look-check", "off").Exit, Is.EqualTo(0));
            Assert.That(CliRunner.Run("rate", original, "2", "up").Exit, Is.EqualTo(0));
            Assert.That(CliRunner.Run("breed", original).Exit, Is.EqualTo(0));
            Assert.That(CliRunner.Run("breed", original).Exit, Is.EqualTo(0));
            string text = File.ReadAllText(Path.Combine(original, PopulationFile));
            var tally = new Dictionary<string, int>(StringComparer.Ordinal);
            int located = 0;
            for (int index = 0; index < PopulationFiles; index++)
            {
                var random = new Random(unchecked(index * 7919 + 2027));
                string session = Path.Combine(folder, index.ToString("D4"));
                CopyFolder(original, session);
                var (altered, change) = AlterSession(text, random);
                File.WriteAllText(Path.Combine(session, PopulationFile), altered);
                string context = $"#{index} population.json ({change})";
                bool named = false;
                foreach (var command in new[] { "list", "breed", "undo" })
                {
                    var (exit, error) = Run(context, command, session);
                    named |= exit != 0 && error.Contains(PopulationFile);
                    // A file cut short is never read as a session, and its error names it.
                    if (change.StartsWith("truncate", StringComparison.Ordinal))
                        Assert.That(error, Does.Contain(PopulationFile + " is damaged"), $"{context}: shaderevo {command}");
                }
                if (named) located++;
                string kind = change.Substring(0, change.IndexOf(':'));
                tally[kind] = tally.TryGetValue(kind, out int n) ? n + 1 : 1;
                Directory.Delete(session, true);
            }
            TestContext.WriteLine($"{PopulationFiles} altered session files ({string.Join(", ", tally.Select(t => $"{t.Value} {t.Key}"))}), {located} errors naming population.json");
            Assert.That(tally.Count, Is.EqualTo(5), "every kind of alteration was tried");
            Assert.That(located, Is.GreaterThan(PopulationFiles / 3), "many alterations are damage the reader reports");
        }

        /// <summary>Alters one value of a session file's text, or cuts it short; says what it did.</summary>
        private static (string Text, string Change) AlterSession(string text, Random random)
        {
            if (random.Next(6) == 0)
            {
                int length = random.Next(text.Length - 1); // at most all but "}\n", never the whole object
                return (text.Substring(0, length), $"truncate: at {length} of {text.Length}");
            }
            var root = (JContainer)JToken.Parse(text);
            var values = root.Descendants().Where(t => !(t is JProperty)).ToList();
            var value = values[random.Next(values.Count)];
            string path = value.Path;
            int kind = random.Next(4);
            switch (kind)
            {
                case 0:
                    var kinds = new JToken[] { "", "x", 0, true, JValue.CreateNull(), new JArray(), new JObject(), 0.5 }.Where(k => k.Type != value.Type).ToList();
                    value.Replace(kinds[random.Next(kinds.Count)]);
                    break;
                case 1:
                    value.Replace(new JToken[] { -1, 0, int.MaxValue, 99999999999L, 1e30, -1e-30 }[random.Next(6)]);
                    break;
                case 2:
                    if (value.Parent is JProperty property) property.Remove();
                    else value.Remove();
                    return (root.ToString(), "remove: " + path);
                default:
                    // Small integers: where an id belongs, another record, one never made, or an id listed twice.
                    value.Replace(new JToken[] { 1, 2, 3, 5, 7, 999 }[random.Next(6)]);
                    break;
            }
            return (root.ToString(), (kind == 0 ? "kind" : kind == 1 ? "number" : "reference") + ": " + path);
        }

        private static void CopyFolder(string from, string to)
        {
            Directory.CreateDirectory(to);
            foreach (var file in Directory.GetFiles(from)) File.Copy(file, Path.Combine(to, Path.GetFileName(file)));
            foreach (var sub in Directory.GetDirectories(from)) CopyFolder(sub, Path.Combine(to, Path.GetFileName(sub)));
        }

        /// <summary>Runs a command; it must exit 0 (with nothing or only <c>warning:</c> lines on standard error), or 1 with exactly one <c>error:</c> line.</summary>
        private static int Expect(string context, params string[] args) => Run(context, args).Exit;

        /// <summary><see cref="Expect"/>, also giving what the command printed on standard error.</summary>
        private static (int Exit, string Error) Run(string context, params string[] args)
        {
            var (exit, _, error) = CliRunner.Run(args);
            string message = error.TrimEnd('\n', '\r');
            if (exit == 0 && message.Length == 0) return (0, error);
            // A preview may warn about what it could not evaluate, one "warning:" line each, and still succeed.
            if (exit == 0 && message.Split('\n').All(line => line.StartsWith("warning: ", StringComparison.Ordinal))) return (0, error);
            Assert.That(exit, Is.EqualTo(1), $"{context}: shaderevo {string.Join(" ", args)} exited {exit}: {error}");
            if (message.Length > 0)
            {
                Assert.That(message, Does.StartWith("error: "), $"{context}: shaderevo {string.Join(" ", args)}");
                Assert.That(message, Does.Not.Contain("\n"), $"{context}: shaderevo {string.Join(" ", args)} printed more than one error line");
            }
            return (exit, error);
        }

        /// <summary>Alters one value of <paramref name="document"/> in place; says what it did.</summary>
        private static string Alter(GraphDocument document, Random random)
        {
            if (random.Next(5) == 0 && document.Format == DocumentFormat.MultiJson && document.Root.Json["m_Edges"] is JsonArray edges && edges.Count > 0)
            {
                // An edge end moved to any slot of any node: an input, its own consumer, a slot id the node lacks.
                var edge = (JsonObject)edges[random.Next(edges.Count)];
                string end = random.Next(2) == 0 ? "m_OutputSlot" : "m_InputSlot";
                var node = document.Nodes[random.Next(document.Nodes.Count)];
                int slotId = node.Slots.Count > 0 && random.Next(4) > 0 ? node.Slots[random.Next(node.Slots.Count)].SlotId : 999;
                edge.Set(end, new JsonObject().Set("m_Node", new JsonObject().Set("m_Id", new JsonString(node.Id))).Set("m_SlotId", JsonNumber.FromInteger(slotId)));
                return $"edge: {end} -> {node.ShortTypeName}.{slotId}";
            }
            var objects = document.AllObjects.Prepend(document.Root).ToList();
            var owner = objects[random.Next(objects.Count)];
            // A member somewhere inside the object: descend a few levels at random.
            JsonNode container = owner.Json;
            var path = new List<string> { owner.ShortTypeName };
            for (int depth = 0; depth < 4; depth++)
            {
                var children = Children(container);
                if (children.Count == 0) break;
                var (key, child) = children[random.Next(children.Count)];
                if (!(child is JsonObject || child is JsonArray) || Children(child).Count == 0 || random.Next(3) == 0) break;
                container = child;
                path.Add(key);
            }
            var members = Children(container);
            if (members.Count == 0) return "kind: nothing to alter in " + string.Join(".", path);
            var (name, value) = members[random.Next(members.Count)];
            path.Add(name);
            int kind = random.Next(4);
            JsonNode replacement;
            switch (kind)
            {
                case 0:
                    replacement = OtherKind(value, random);
                    break;
                case 1:
                    replacement = new[] { JsonNumber.FromFloat(1e30f), JsonNumber.FromFloat(-1e30f), JsonNumber.FromInteger(-1), JsonNumber.FromInteger(int.MaxValue), JsonNumber.FromFloat(1e-30f) }[random.Next(5)];
                    break;
                case 2:
                    if (container is JsonObject obj)
                    {
                        obj.Remove(name);
                        return "remove: " + string.Join(".", path);
                    }
                    ((JsonArray)container).RemoveAt(int.Parse(name));
                    return "remove: " + string.Join(".", path);
                default:
                    var ids = document.AllObjects.Select(o => o.Id).ToList();
                    string id = random.Next(3) == 0 ? "0123456789abcdef0123456789abcdef" : ids[random.Next(ids.Count)];
                    replacement = random.Next(2) == 0 ? new JsonObject().Set("m_Id", new JsonString(id)) : (JsonNode)new JsonString(id);
                    break;
            }
            if (container is JsonObject target) target.Set(name, replacement);
            else
            {
                var array = (JsonArray)container;
                int at = int.Parse(name);
                array.RemoveAt(at);
                array.Insert(at, replacement);
            }
            return (kind == 0 ? "kind" : kind == 1 ? "number" : "reference") + ": " + string.Join(".", path);
        }

        private static List<(string Key, JsonNode Value)> Children(JsonNode node) => node switch
        {
            JsonObject obj => obj.Members.Select(m => (m.Key, m.Value)).ToList(),
            JsonArray array => array.Items.Select((item, i) => (i.ToString(), item)).ToList(),
            _ => new List<(string, JsonNode)>(),
        };

        private static JsonNode OtherKind(JsonNode value, Random random)
        {
            var choices = new JsonNode[]
            {
                new JsonString(""), new JsonString("x"), JsonNumber.FromInteger(0), JsonLiteral.FromBoolean(true), JsonLiteral.Null(),
                new JsonArray(), new JsonObject(), new JsonObject().Set("x", new JsonString("")),
            }.Where(c => c.Kind != value.Kind).ToList();
            return choices[random.Next(choices.Count)];
        }
    }
}
