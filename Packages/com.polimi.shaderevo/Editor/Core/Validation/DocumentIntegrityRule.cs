#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>What reading found: duplicate ids, dangling references and orphan edges (see <see cref="GraphDocument.Diagnostics"/>).</summary>
    public sealed class DocumentIntegrityRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems) => problems.AddRange(context.Document.Diagnostics);
    }
}
