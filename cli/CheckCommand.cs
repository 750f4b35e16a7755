using System;
using System.Collections.Generic;
using System.CommandLine;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Json;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo check PATH... [--json]</c>: validates graphs and prints what is wrong.</summary>
    internal static class CheckCommand
    {
        public static Command Create()
        {
            var paths = new Argument<string[]>("PATH")
            {
                Description = "Shader Graph files, or folders searched recursively for .shadergraph and .shadersubgraph files",
                Arity = ArgumentArity.OneOrMore,
            };
            var json = new Option<bool>("--json") { Description = "Print the diagnostics of every file as JSON" };
            var command = new Command("check", "Validate graphs as stock Shader Graph would; exit 0 only when every file is valid.") { paths, json };
            command.SetAction(result => Run(result.GetValue(paths)!, result.GetValue(json)));
            return command;
        }

        private static int Run(string[] paths, bool asJson)
        {
            var validator = new GraphValidator(NodeCatalog.Default);
            var missing = new List<string>();
            var files = ShaderGraphFiles.Find(paths, missing);
            var results = new List<FileCheck>();
            foreach (var file in files) results.Add(FileCheck.Run(file, validator));
            int valid = results.FindAll(r => r.Valid).Count;
            int unreadable = results.FindAll(r => !r.Readable).Count + missing.Count;
            int invalid = results.Count - valid - results.FindAll(r => !r.Readable).Count;
            if (asJson)
            {
                Console.WriteLine(JsonPrinter.Print(Json(results, missing, valid, invalid, unreadable), 0, "\n"));
            }
            else
            {
                foreach (var path in missing) Console.WriteLine($"{path}: no such file or folder");
                foreach (var result in results)
                {
                    if (result.Valid) continue;
                    if (!result.Readable)
                    {
                        Console.WriteLine($"unreadable: {result.ReadError}");
                        continue;
                    }
                    Console.WriteLine($"{result.Path}: invalid");
                    foreach (var diagnostic in result.Diagnostics) Console.WriteLine("  " + diagnostic);
                }
                Console.WriteLine($"check: {results.Count + missing.Count} files, {valid} valid, {invalid} invalid, {unreadable} unreadable");
            }
            return valid == results.Count && missing.Count == 0 && results.Count > 0 ? 0 : 1;
        }

        private static JsonObject Json(List<FileCheck> results, List<string> missing, int valid, int invalid, int unreadable)
        {
            var files = new JsonArray();
            foreach (var path in missing)
                files.Add(new JsonObject().Set("file", new JsonString(path)).Set("status", new JsonString("unreadable")).Set("error", new JsonString("no such file or folder")).Set("diagnostics", new JsonArray()));
            foreach (var result in results)
            {
                var diagnostics = new JsonArray();
                foreach (var d in result.Diagnostics)
                    diagnostics.Add(new JsonObject()
                        .Set("severity", new JsonString(d.Severity == DiagnosticSeverity.Error ? "error" : "warning"))
                        .Set("objectId", d.ObjectId == null ? (JsonNode)JsonLiteral.Null() : new JsonString(d.ObjectId))
                        .Set("message", new JsonString(d.Message)));
                var entry = new JsonObject()
                    .Set("file", new JsonString(result.Path))
                    .Set("status", new JsonString(!result.Readable ? "unreadable" : result.Valid ? "valid" : "invalid"));
                if (result.ReadError != null) entry.Set("error", new JsonString(result.ReadError));
                files.Add(entry.Set("diagnostics", diagnostics));
            }
            var summary = new JsonObject()
                .Set("files", JsonNumber.FromInteger(results.Count + missing.Count))
                .Set("valid", JsonNumber.FromInteger(valid))
                .Set("invalid", JsonNumber.FromInteger(invalid))
                .Set("unreadable", JsonNumber.FromInteger(unreadable));
            return new JsonObject().Set("files", files).Set("summary", summary);
        }
    }
}
