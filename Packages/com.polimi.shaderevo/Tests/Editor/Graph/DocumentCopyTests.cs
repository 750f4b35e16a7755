#nullable enable
using System;
using System.Linq;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>A document's copy is what reading its text again gives, for every corpus file and after edits.</summary>
    [TestFixture]
    public sealed class DocumentCopyTests
    {
        private static void AssertSameAsReread(GraphDocument document, string what)
        {
            var copy = document.Copy();
            var reread = GraphDocument.Parse(document.ToText(), document.FilePath);
            Assert.That(copy.ToText(), Is.EqualTo(document.ToText()), what);
            Assert.That(copy.Nodes.Select(n => n.Id + n.TypeName + string.Concat(n.Slots.Select(s => s.Id))), Is.EqualTo(reread.Nodes.Select(n => n.Id + n.TypeName + string.Concat(n.Slots.Select(s => s.Id)))), what);
            Assert.That(copy.Edges.Select(e => e.ToString()), Is.EqualTo(reread.Edges.Select(e => e.ToString())), what);
            Assert.That(copy.Diagnostics.Select(d => d.ToString()), Is.EqualTo(reread.Diagnostics.Select(d => d.ToString())), what);
            Assert.That(copy.Properties.Count + copy.Keywords.Count + copy.Targets.Count, Is.EqualTo(reread.Properties.Count + reread.Keywords.Count + reread.Targets.Count), what);
        }

        [TestCaseSource(typeof(Corpus), nameof(Corpus.FileCases))]
        public void ACopyIsTheDocumentReadAgain(string file)
        {
            var document = GraphDocument.Load(Corpus.PathOf(file));
            AssertSameAsReread(document, file);
            if (document.Format != DocumentFormat.MultiJson || document.Targets.Count == 0) return;
            // And after the edits the operators make, the copy of an edited document too.
            var (child, operations) = new Mutator(StandardMutations.Create(NodeCatalog.Default, 1.0), NodeCatalog.Default).Mutate(document, 3, MutationStrength.High, new Random(file.Length));
            AssertSameAsReread(child, file + " after " + string.Join("; ", operations));
            var edited = child.Copy();
            Assert.That(edited.ToText(), Is.EqualTo(child.ToText()));
            Assert.That(child.Copy().Nodes.First().Json, Is.Not.SameAs(child.Nodes.First().Json), "the copy has its own objects");
        }
    }
}
