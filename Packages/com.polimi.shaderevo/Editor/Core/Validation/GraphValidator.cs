#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>
    /// Finds everything that would make stock Shader Graph reject a graph, repair it silently, or
    /// compile a different shader: broken references, invalid edges, cycles, stage conflicts, slots
    /// that differ from the node's code, blocks the target cannot use.
    /// </summary>
    public sealed class GraphValidator
    {
        private readonly NodeCatalog catalog;
        private readonly IReadOnlyList<IValidationRule> rules;

        /// <summary>A validator with the standard rules.</summary>
        public GraphValidator(NodeCatalog catalog) : this(catalog, new IValidationRule[]
        {
            new DocumentIntegrityRule(),
            new EdgeRule(),
            new SingleEdgePerInputRule(),
            new CycleRule(),
            new StageRule(),
            new CatalogSlotRule(),
            new BlockTargetRule(),
        }) { }

        /// <summary>A validator with the given rules.</summary>
        public GraphValidator(NodeCatalog catalog, IReadOnlyList<IValidationRule> rules)
        {
            this.catalog = catalog ?? throw new ArgumentNullException(nameof(catalog));
            this.rules = rules ?? throw new ArgumentNullException(nameof(rules));
        }

        /// <summary>Every problem found, errors and warnings, in rule order.</summary>
        public IReadOnlyList<GraphDiagnostic> Validate(GraphDocument document)
        {
            var context = new ValidationContext(document, catalog);
            var problems = new List<GraphDiagnostic>();
            foreach (var rule in rules) rule.Check(context, problems);
            return problems;
        }

        /// <summary>Whether <paramref name="document"/> has no error (warnings allowed).</summary>
        public bool IsValid(GraphDocument document)
        {
            foreach (var problem in Validate(document))
                if (problem.Severity == DiagnosticSeverity.Error) return false;
            return true;
        }
    }
}
