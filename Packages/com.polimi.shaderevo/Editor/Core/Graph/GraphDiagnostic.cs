#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>A problem found in a graph: how serious, which object, and what, in words a person understands.</summary>
    public sealed class GraphDiagnostic
    {
        /// <summary>Creates a diagnostic.</summary>
        public GraphDiagnostic(DiagnosticSeverity severity, string? objectId, string message)
        {
            Severity = severity;
            ObjectId = objectId;
            Message = message;
        }

        /// <summary>How serious it is.</summary>
        public DiagnosticSeverity Severity { get; }

        /// <summary>The object (node, slot, property, ...) it is about; null for the graph as a whole.</summary>
        public string? ObjectId { get; }

        /// <summary>What is wrong.</summary>
        public string Message { get; }

        /// <inheritdoc />
        public override string ToString() =>
            (Severity == DiagnosticSeverity.Error ? "error" : "warning") + (ObjectId != null ? $" [{ObjectId}]" : "") + ": " + Message;
    }
}
