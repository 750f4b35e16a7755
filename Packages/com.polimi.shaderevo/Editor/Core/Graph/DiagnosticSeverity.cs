#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>How serious a diagnostic is.</summary>
    public enum DiagnosticSeverity
    {
        /// <summary>Unity accepts it, silently repairing it on load (an orphan edge, a dangling reference).</summary>
        Warning,
        /// <summary>Unity loads the file wrongly or the shader fails.</summary>
        Error,
    }
}
