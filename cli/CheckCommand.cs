using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Linq;
using Newtonsoft.Json.Linq;
using Polimi.ShaderEvo.Core;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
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
                Console.WriteLine(PlainJson.Print(Json(results, missing, valid, invalid, unreadable)));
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

        private static JObject Json(List<FileCheck> results, List<string> missing, int valid, int invalid, int unreadable)
        {
            var files = new JArray();
            foreach (var path in missing)
                files.Add(new JObject { ["file"] = path, ["status"] = "unreadable", ["error"] = "no such file or folder", ["diagnostics"] = new JArray() });
            foreach (var result in results)
            {
                var entry = new JObject
                {
                    ["file"] = result.Path,
                    ["status"] = !result.Readable ? "unreadable" : result.Valid ? "valid" : "invalid",
                };
                if (result.ReadError != null) entry["error"] = result.ReadError;
                entry["diagnostics"] = new JArray(result.Diagnostics.Select(d => new JObject
                {
                    ["severity"] = d.Severity == DiagnosticSeverity.Error ? "error" : "warning",
                    ["objectId"] = d.ObjectId == null ? JValue.CreateNull() : (JToken)d.ObjectId,
                    ["message"] = d.Message,
                }));
                files.Add(entry);
            }
            return new JObject
            {
                ["files"] = files,
                ["summary"] = new JObject
                {
                    ["files"] = results.Count + missing.Count,
                    ["valid"] = valid,
                    ["invalid"] = invalid,
                    ["unreadable"] = unreadable,
                },
            };
        }
    }
}
