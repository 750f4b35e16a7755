#nullable enable
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;
using Polimi.ShaderEvo.Core.Validation;

namespace Polimi.ShaderEvo.Core.Tests.Validation
{
    /// <summary>No false errors: every corpus graph Unity accepts validates without an error.</summary>
    [TestFixture]
    public sealed class CorpusValidationTests
    {
        private static readonly GraphValidator Validator = new GraphValidator(NodeCatalog.Default);

        /// <summary>Corpus files that are really broken, with the reason; empty while none is.</summary>
        private static readonly Dictionary<string, string> KnownBroken = new Dictionary<string, string>();

        [TestCaseSource(typeof(Corpus), nameof(Corpus.FileCases))]
        public void ValidatesClean(string relative)
        {
            var document = GraphDocument.Load(Corpus.PathOf(relative));
            var errors = Validator.Validate(document).Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
            if (KnownBroken.ContainsKey(relative))
            {
                Assert.That(errors, Is.Not.Empty, $"{relative} is listed as broken ({KnownBroken[relative]}) but validates clean");
                return;
            }
            Assert.That(errors, Is.Empty, string.Join("\n", errors));
        }
    }
}
