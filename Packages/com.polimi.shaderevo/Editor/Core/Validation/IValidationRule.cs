#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>One check of a graph: adds a diagnostic for each problem it finds.</summary>
    public interface IValidationRule
    {
        /// <summary>Checks <paramref name="context"/>'s document and appends what is wrong to <paramref name="problems"/>.</summary>
        void Check(ValidationContext context, List<GraphDiagnostic> problems);
    }
}
