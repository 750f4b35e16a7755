#nullable enable
using System.IO;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Upgrade;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// Reads a graph to breed from: a shader graph (not a sub-graph) that validates clean, legacy
    /// graphs upgraded in memory. The file is only read. An invalid graph could only have invalid
    /// offspring, so it is refused with its errors.
    /// </summary>
    public static class SeedLoader
    {
        /// <summary>The graph in <paramref name="path"/>, ready to breed from.</summary>
        /// <exception cref="EvolutionException">The file is missing, unreadable, not a shader graph, or invalid; the message names the file and the problems.</exception>
        public static GraphDocument Load(string path, GraphValidator validator)
        {
            try
            {
                if (!File.Exists(path)) throw new EvolutionException($"seed {path}: no such file");
                var document = LegacyUpgrader.LoadMultiJson(path);
                if (document.Targets.Count == 0 && document.MasterNode == null)
                    throw new EvolutionException($"seed {path}: it is not a shader graph with a master stack (a sub-graph?)");
                var errors = validator.Validate(document).Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
                if (errors.Count > 0)
                    throw new EvolutionException($"seed {path} is not a valid shader graph, so its offspring could not be: {string.Join("; ", errors.Take(5))}");
                return document;
            }
            catch (ShaderGraphFormatException e)
            {
                throw new EvolutionException($"seed {e.Message}", e);
            }
        }
    }
}
