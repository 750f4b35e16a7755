using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>
    /// The sessions of a <c>simulate-suite</c> run as its runs.tsv lists them, read back to compare runs. A file that is
    /// not such a table is an <see cref="EvolutionException"/> naming the file, the line and the column.
    /// </summary>
    internal static class SuiteRunsFile
    {
        /// <summary>One session: its noise level, target, target's project, mode, seed, and whether and when it reached the target.</summary>
        public sealed class Row
        {
            public Row(double noise, int target, string project, SessionMode mode, int rng, bool reached, double userSeconds, int steps)
            {
                Noise = noise;
                Target = target;
                Project = project;
                Mode = mode;
                Rng = rng;
                Reached = reached;
                UserSeconds = userSeconds;
                Steps = steps;
            }

            public double Noise { get; }
            public int Target { get; }
            public string Project { get; }
            public SessionMode Mode { get; }
            public int Rng { get; }
            public bool Reached { get; }
            public double UserSeconds { get; }
            public int Steps { get; }

            /// <summary>What pairs a session with the same one in another run: noise, target and seed.</summary>
            public (double Noise, int Target, int Rng) Key => (Noise, Target, Rng);
        }

        private static readonly string[] Needed = { "noise", "target", "project", "mode", "rng", "reached", "steps", "userSeconds" };

        /// <summary>The rows of the runs.tsv at <paramref name="path"/>.</summary>
        public static IReadOnlyList<Row> Read(string path)
        {
            string[] lines;
            try
            {
                lines = File.ReadAllLines(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new EvolutionException($"{path}: cannot read it ({e.Message})");
            }
            if (lines.Length == 0) throw new EvolutionException($"{path}: line 1: expected the header of a simulate-suite runs.tsv, found an empty file");
            var header = lines[0].Split('\t');
            var column = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int i = 0; i < header.Length; i++) column[header[i]] = i;
            var missing = Needed.Where(n => !column.ContainsKey(n)).ToList();
            if (missing.Count > 0) throw new EvolutionException($"{path}: line 1: expected the header of a simulate-suite runs.tsv, missing the column{(missing.Count > 1 ? "s" : "")} {string.Join(", ", missing)}");
            var rows = new List<Row>();
            var seen = new HashSet<(double, int, int, SessionMode)>();
            for (int l = 1; l < lines.Length; l++)
            {
                if (lines[l].Length == 0) continue;
                var cells = lines[l].Split('\t');
                string Cell(string name)
                {
                    int c = column[name];
                    if (c >= cells.Length) throw new EvolutionException($"{path}: line {l + 1}: expected {header.Length} tab-separated columns, found {cells.Length} (no {name})");
                    return cells[c];
                }
                Exception Bad(string name, string expected) => new EvolutionException($"{path}: line {l + 1}, column {name}: expected {expected}, found \"{Cell(name)}\"");
                double Number(string name) =>
                    double.TryParse(Cell(name), NumberStyles.Float, CultureInfo.InvariantCulture, out double v) && !double.IsNaN(v) && !double.IsInfinity(v) && v >= 0 ? v : throw Bad(name, "a number of at least 0");
                int Integer(string name) => int.TryParse(Cell(name), NumberStyles.None, CultureInfo.InvariantCulture, out int v) ? v : throw Bad(name, "a whole number of at least 0");
                var mode = BreedingSchemes.FromName(Cell("mode")) ?? throw Bad("mode", "steady or baseline");
                bool reached = Cell("reached") switch { "1" => true, "0" => false, _ => throw Bad("reached", "1 or 0") };
                if (Cell("project").Length == 0) throw Bad("project", "the target's project");
                var row = new Row(Number("noise"), Integer("target"), Cell("project"), mode, Integer("rng"), reached, Number("userSeconds"), Integer("steps"));
                if (!seen.Add((row.Noise, row.Target, row.Rng, row.Mode)))
                    throw new EvolutionException($"{path}: line {l + 1}: a second session of target {row.Target}, rng {row.Rng}, {Cell("mode")} mode at noise {Cell("noise")}");
                rows.Add(row);
            }
            return rows;
        }
    }
}
