#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>The validation of one file: unreadable (with the read error), or its diagnostics.</summary>
    public sealed class FileCheck
    {
        private FileCheck(string path, string? readError, IReadOnlyList<GraphDiagnostic> diagnostics)
        {
            Path = path;
            ReadError = readError;
            Diagnostics = diagnostics;
        }

        /// <summary>The file.</summary>
        public string Path { get; }

        /// <summary>Why the file could not be read, or null.</summary>
        public string? ReadError { get; }

        /// <summary>Everything the validator found (empty when unreadable).</summary>
        public IReadOnlyList<GraphDiagnostic> Diagnostics { get; }

        /// <summary>Whether the file could be read.</summary>
        public bool Readable => ReadError == null;

        /// <summary>Readable and without errors (warnings allowed).</summary>
        public bool Valid
        {
            get
            {
                if (!Readable) return false;
                foreach (var diagnostic in Diagnostics)
                    if (diagnostic.Severity == DiagnosticSeverity.Error) return false;
                return true;
            }
        }

        /// <summary>Reads and validates <paramref name="path"/>.</summary>
        public static FileCheck Run(string path, GraphValidator validator)
        {
            try
            {
                // Validation reads members lazily, so a member of the wrong kind can surface here too.
                return new FileCheck(path, null, validator.Validate(GraphDocument.Load(path)));
            }
            catch (ShaderGraphFormatException e)
            {
                return new FileCheck(path, e.Message, System.Array.Empty<GraphDiagnostic>());
            }
        }
    }
}
