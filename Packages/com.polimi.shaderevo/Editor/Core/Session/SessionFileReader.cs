#nullable enable
using System;
using System.Globalization;
using System.IO;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// Parses a population file with Newtonsoft and reads its members by kind, with errors that
    /// name the file, the line and column, the member's path and what was expected (a damaged
    /// session must say where to look, not just that it failed).
    /// </summary>
    internal sealed class SessionFileReader
    {
        private static readonly JsonLoadSettings LoadSettings = new JsonLoadSettings
        {
            LineInfoHandling = LineInfoHandling.Load,
            // ShaderEvo never writes a member twice: a second one is damage, not an update to apply silently.
            DuplicatePropertyNameHandling = DuplicatePropertyNameHandling.Error,
            CommentHandling = CommentHandling.Ignore,
        };

        private readonly string path;

        public SessionFileReader(string path) => this.path = path;

        /// <summary>The JSON value of <paramref name="text"/>; text that is not one JSON value is a located <see cref="EvolutionException"/>.</summary>
        public JToken Parse(string text)
        {
            if (text.Trim().Length == 0) throw new EvolutionException($"{path} is damaged: {path}: expected a ShaderEvo session file, found an empty file");
            try
            {
                // Strings stay strings (no dates guessed from their text), and numbers with a fraction stay doubles.
                using var reader = new JsonTextReader(new StringReader(text)) { DateParseHandling = DateParseHandling.None, FloatParseHandling = FloatParseHandling.Double };
                var root = JToken.ReadFrom(reader, LoadSettings);
                // Reading on is what makes Newtonsoft reject text after the root value (only comments may follow it).
                while (reader.Read()) { }
                return root;
            }
            catch (JsonReaderException e)
            {
                string member = string.IsNullOrEmpty(e.Path) ? "" : e.Path + ": ";
                string where = e.LineNumber > 0 ? $"{path}:{e.LineNumber}:{e.LinePosition}" : path;
                throw new EvolutionException($"{path} is damaged: {where}: {member}expected valid JSON: {FirstSentence(e.Message)}", e);
            }
        }

        /// <summary>An error about <paramref name="member"/> with no position (a value that is well formed but wrong with the rest).</summary>
        public EvolutionException Fail(string member, string problem) => new EvolutionException($"{path}: {member}: {problem}");

        public JObject Object(JToken? node, string member) =>
            node as JObject ?? throw Fail(node, member, $"expected an object, found {Describe(node)}");

        public JArray Array(JObject json, string name, string? owner = null) =>
            json[name] as JArray ?? throw Fail(json[name] ?? json, Name(owner, name), $"expected an array, found {Describe(json[name])}");

        public string String(JObject json, string name, string? owner = null) => StringValue(json[name] ?? json, Name(owner, name), json[name] == null);

        public string StringValue(JToken? node, string member, bool missing = false) =>
            !missing && node is JValue { Type: JTokenType.String, Value: string text } ? text
                : throw Fail(node, member, $"expected a string, found {(missing ? "nothing" : Describe(node))}");

        public long Integer(JObject json, string name, string? owner = null) =>
            json[name] == null ? throw Fail(json, Name(owner, name), "expected an integer, found nothing") : Integer(json[name], Name(owner, name));

        /// <summary>An integer within the range of an int (ids, counts and steps are ints in memory).</summary>
        public long Integer(JToken? node, string member) =>
            node is JValue { Type: JTokenType.Integer, Value: long value } && value >= int.MinValue && value <= int.MaxValue
                ? value : throw Fail(node, member, $"expected an integer, found {Describe(node)}");

        public double Number(JObject json, string name, string owner)
        {
            var node = json[name];
            double value = node is JValue { Type: JTokenType.Integer } || node is JValue { Type: JTokenType.Float } ? (double)node : double.NaN;
            // Newtonsoft reads NaN and Infinity literals (and, on .NET, overflows to infinity): none is a setting.
            return !double.IsNaN(value) && !double.IsInfinity(value) ? value
                : throw Fail(node ?? json, Name(owner, name), $"expected a finite number, found {Describe(node)}");
        }

        /// <summary>A finite number that is an element of an array (<paramref name="node"/> is never missing there).</summary>
        public double NumberValue(JToken node, string member)
        {
            double value = node is JValue { Type: JTokenType.Integer } || node is JValue { Type: JTokenType.Float } ? (double)node : double.NaN;
            return !double.IsNaN(value) && !double.IsInfinity(value) ? value : throw Fail(node, member, $"expected a finite number, found {Describe(node)}");
        }

        public bool Boolean(JObject json, string name, string owner) =>
            json[name] is JValue { Type: JTokenType.Boolean, Value: bool value } ? value
                : throw Fail(json[name] ?? json, Name(owner, name), $"expected true or false, found {Describe(json[name])}");

        private EvolutionException Fail(JToken? node, string member, string problem) =>
            node == null ? Fail(member, problem) : new EvolutionException($"{Where(node)}: {member}: {problem}");

        private string Where(IJsonLineInfo node) => node.HasLineInfo() ? $"{path}:{node.LineNumber}:{node.LinePosition}" : path;

        private static string Name(string? owner, string name) => owner == null ? name : owner + "." + name;

        private static string Describe(JToken? node) => node?.Type switch
        {
            null => "nothing",
            JTokenType.Integer => "the number " + Convert.ToString(((JValue)node).Value, CultureInfo.InvariantCulture),
            JTokenType.Float => "the number " + ((double)node).ToString("R", CultureInfo.InvariantCulture),
            JTokenType.Object => "an object",
            JTokenType.Array => "an array",
            JTokenType.String => "a string",
            JTokenType.Boolean => (bool)node ? "true" : "false",
            JTokenType.Null => "null",
            var other => other.ToString()!.ToLowerInvariant(),
        };

        /// <summary>Newtonsoft's message without the path and position it appends (the error already leads with them).</summary>
        private static string FirstSentence(string message)
        {
            int end = message.IndexOf(". Path ", StringComparison.Ordinal);
            if (end < 0) end = message.IndexOf(", line ", StringComparison.Ordinal);
            return end > 0 ? message.Substring(0, end) : message.TrimEnd('.');
        }
    }
}
