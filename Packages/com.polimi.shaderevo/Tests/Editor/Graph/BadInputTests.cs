#nullable enable
using System;
using System.IO;
using System.Text;
using NUnit.Framework;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Tests.Support;

namespace Polimi.ShaderEvo.Core.Tests.Graph
{
    /// <summary>
    /// Every kind of bad input gives a <see cref="ShaderGraphFormatException"/> (or a diagnostic for
    /// what Unity tolerates) that names the file, the place and what was expected; never another exception.
    /// </summary>
    [TestFixture]
    public sealed class BadInputTests
    {
        private const string File = "Bad.shadergraph";

        private const string SmallGraph =
            "{\n    \"m_SGVersion\": 3,\n    \"m_Type\": \"UnityEditor.ShaderGraph.GraphData\",\n    \"m_ObjectId\": \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\",\n" +
            "    \"m_Properties\": [],\n    \"m_Nodes\": [\n        {\n            \"m_Id\": \"bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb\"\n        }\n    ],\n    \"m_Edges\": []\n}\n\n" +
            "{\n    \"m_SGVersion\": 0,\n    \"m_Type\": \"UnityEditor.ShaderGraph.AddNode\",\n    \"m_ObjectId\": \"bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb\",\n    \"m_Name\": \"Add\",\n    \"m_Slots\": []\n}\n\n";

        private static ShaderGraphFormatException Fails(byte[] bytes) =>
            Assert.Throws<ShaderGraphFormatException>(() => GraphDocument.FromBytes(bytes, File))!;

        private static ShaderGraphFormatException Fails(string text) => Fails(Encoding.UTF8.GetBytes(text));

        private static void NamesFileAndPlace(ShaderGraphFormatException e, int line, int column)
        {
            Assert.That(e.File, Is.EqualTo(File));
            Assert.That(e.Message, Does.StartWith($"{File}:{line}:{column}: "));
            Assert.That((e.Line, e.Column), Is.EqualTo((line, column)));
        }

        [Test]
        public void SmallGraphIsValid()
        {
            var document = GraphDocument.Parse(SmallGraph, File);
            Assert.That(document.Nodes.Count, Is.EqualTo(1));
            Assert.That(document.Diagnostics, Is.Empty);
        }

        [Test]
        public void EmptyFile()
        {
            var e = Fails(Array.Empty<byte>());
            Assert.That(e.Message, Is.EqualTo($"{File}:1:1: the file is empty: expected a Shader Graph document (a JSON object)"));
        }

        [Test]
        public void ByteOrderMarkIsAcceptedAndKept()
        {
            var bytes = new byte[] { 0xEF, 0xBB, 0xBF }.Concat(Encoding.UTF8.GetBytes(SmallGraph));
            var document = GraphDocument.FromBytes(bytes, File);
            Assert.That(document.Nodes.Count, Is.EqualTo(1));
            Assert.That(document.ToBytes(), Is.EqualTo(bytes));
        }

        [Test]
        public void ByteOrderMarkAlone()
        {
            var e = Fails(new byte[] { 0xEF, 0xBB, 0xBF });
            Assert.That(e.Message, Does.Contain("the file is empty"));
        }

        [Test]
        public void Utf16File()
        {
            var e = Fails(new byte[] { 0xFF, 0xFE, (byte)'{', 0 });
            Assert.That(e.Message, Does.Contain("UTF-16").And.Contain("expected UTF-8"));
        }

        [Test]
        public void TruncatedJson()
        {
            string cut = SmallGraph.Substring(0, SmallGraph.IndexOf("\"m_Edges\"", StringComparison.Ordinal) + 4);
            var e = Fails(cut);
            Assert.That(e.Message, Does.Contain("expected a closing '\"'"));
            NamesFileAndPlace(e, 11, 5);
        }

        [Test]
        public void TruncatedAfterAValue()
        {
            var e = Fails("{\n    \"m_SGVersion\": 3,\n    \"m_Type\": \"UnityEditor.ShaderGraph.GraphData\"");
            Assert.That(e.Message, Does.EndWith("expected ',' or '}' after the value of \"m_Type\", found the end of the file"));
        }

        [Test]
        public void InvalidJson()
        {
            var e = Fails(SmallGraph.Replace("\"m_Name\": \"Add\"", "\"m_Name\" = \"Add\""));
            NamesFileAndPlace(e, 18, 14);
            Assert.That(e.Problem, Is.EqualTo("expected ':' after member name \"m_Name\", found '='"));
        }

        [Test]
        public void ValueOfTheWrongKind()
        {
            var e = Fails(SmallGraph.Replace("\"m_Properties\": []", "\"m_Properties\": 5"));
            NamesFileAndPlace(e, 5, 21);
            Assert.That(e.Problem, Is.EqualTo("expected \"m_Properties\" to be an array, found a number"));
            Assert.That(e.ObjectId, Is.EqualTo("aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"));
        }

        [Test]
        public void SlotIdOfTheWrongKind()
        {
            string text = SmallGraph.Replace("\"m_Slots\": []", "\"m_Slots\": [\n        {\n            \"m_Id\": \"cccccccccccccccccccccccccccccccc\"\n        }\n    ]")
                + "{\n    \"m_SGVersion\": 0,\n    \"m_Type\": \"UnityEditor.ShaderGraph.Vector1MaterialSlot\",\n    \"m_ObjectId\": \"cccccccccccccccccccccccccccccccc\",\n    \"m_Id\": \"zero\"\n}\n\n";
            var e = Fails(text);
            Assert.That(e.Problem, Is.EqualTo("expected \"m_Id\" to be a number, found a string"));
            Assert.That(e.ObjectId, Is.EqualTo("bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb"));
        }

        [Test]
        public void DanglingReferencesAreDiagnosed()
        {
            string text = SmallGraph
                .Replace("\"m_Nodes\": [\n", "\"m_Nodes\": [\n        {\n            \"m_Id\": \"dddddddddddddddddddddddddddddddd\"\n        },\n")
                .Replace("\"m_Edges\": []", "\"m_Edges\": [\n        {\n            \"m_OutputSlot\": {\n                \"m_Node\": {\n                    \"m_Id\": \"eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee\"\n                },\n                \"m_SlotId\": 0\n            },\n            \"m_InputSlot\": {\n                \"m_Node\": {\n                    \"m_Id\": \"bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb\"\n                },\n                \"m_SlotId\": 1\n            }\n        }\n    ]");
            var document = GraphDocument.Parse(text, File);
            Assert.That(document.Nodes.Count, Is.EqualTo(1), "the missing node is left out, as Unity does");
            Assert.That(document.Diagnostics, Has.Some.Matches<GraphDiagnostic>(d => d.Message.Contains("node dddddddddddddddddddddddddddddddd is listed but not in the file")));
            Assert.That(document.Diagnostics, Has.Some.Matches<GraphDiagnostic>(d => d.Message.Contains("refers to node eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee, which is not in the graph")));
            Assert.That(document.Diagnostics, Has.Some.Matches<GraphDiagnostic>(d => d.Message.Contains("refers to slot 1, which node AddNode")));
            Assert.That(document.ToText(), Is.EqualTo(text), "a file with dangling references still round-trips");
        }

        [Test]
        public void DuplicateIdsAreDiagnosed()
        {
            string text = SmallGraph + SmallGraph.Substring(SmallGraph.IndexOf("\n\n", StringComparison.Ordinal) + 2);
            var document = GraphDocument.Parse(text, File);
            Assert.That(document.Diagnostics, Has.Some.Matches<GraphDiagnostic>(d =>
                d.Severity == DiagnosticSeverity.Error && d.ObjectId == "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb" && d.Message.Contains("used by more than one object")));
            Assert.That(document.ToText(), Is.EqualTo(text));
        }

        [Test]
        public void ObjectWithoutType()
        {
            var e = Fails(SmallGraph.Replace("    \"m_Type\": \"UnityEditor.ShaderGraph.AddNode\",\n", ""));
            NamesFileAndPlace(e, 14, 1);
            Assert.That(e.Problem, Does.StartWith("expected every object after the first to have a non-empty \"m_Type\""));
        }

        [Test]
        public void FirstObjectIsNotAGraph()
        {
            var e = Fails("{\n    \"name\": \"package\"\n}\n");
            NamesFileAndPlace(e, 1, 1);
            Assert.That(e.Problem, Does.Contain("neither \"m_Type\"").And.Contain("nor \"m_SerializableNodes\""));
        }

        [Test]
        public void JunkBetweenObjects()
        {
            var e = Fails(SmallGraph.Replace("}\n\n{\n    \"m_SGVersion\": 0", "}\n\nx{\n    \"m_SGVersion\": 0"));
            NamesFileAndPlace(e, 14, 1);
        }

        [Test]
        public void BlankLineInsideAnObject()
        {
            // Unity cuts objects at blank lines, so one inside an object breaks the file for Unity too.
            var e = Fails(SmallGraph.Replace("    \"m_Name\": \"Add\",\n", "\n    \"m_Name\": \"Add\",\n"));
            Assert.That(e.Problem, Is.EqualTo("expected a member name in quotes, found a blank line, where Unity ends an object"));
            Assert.That(e.Line, Is.EqualTo(18));
        }

        [Test]
        public void ObjectsWithoutABlankLineBetween()
        {
            var e = Fails(SmallGraph.Replace("}\n\n{\n    \"m_SGVersion\": 0", "}\n{\n    \"m_SGVersion\": 0"));
            NamesFileAndPlace(e, 13, 1);
            Assert.That(e.Problem, Does.StartWith("expected a blank line between two objects"));
        }

        [Test]
        public void WindowsLineEndingsAndExtraBlankLinesRoundTrip()
        {
            string crlf = SmallGraph.Replace("\n", "\r\n");
            var document = GraphDocument.Parse(crlf, File);
            Assert.That(document.Nodes.Count, Is.EqualTo(1));
            Assert.That(document.ToText(), Is.EqualTo(crlf));
            string spaced = SmallGraph.Replace("}\n\n{", "}\n\n\n\n{");
            Assert.That(GraphDocument.Parse(spaced, File).ToText(), Is.EqualTo(spaced));
        }

        [Test]
        public void DeeplyNestedJson()
        {
            string deep = "{\n    \"m_SGVersion\": 3,\n    \"m_Type\": \"UnityEditor.ShaderGraph.GraphData\",\n    \"m_Path\": " + new string('[', 100000);
            var e = Fails(deep);
            Assert.That(e.Problem, Does.StartWith("expected JSON nested at most 128 levels deep"));
            Assert.That(e.Line, Is.EqualTo(4));
        }

        [Test]
        public void BinaryGarbage()
        {
            var random = new Random(7);
            var bytes = new byte[4096];
            random.NextBytes(bytes);
            bytes[100] = 0;
            var e = Fails(bytes);
            Assert.That(e.Problem, Does.StartWith("the file holds binary data (a NUL byte at byte offset"));
        }

        [Test]
        public void InvalidUtf8()
        {
            var bytes = Encoding.UTF8.GetBytes(SmallGraph);
            bytes[30] = 0xC3;
            bytes[31] = 0x28;
            var e = Fails(bytes);
            Assert.That(e.Problem, Does.StartWith("the file is not valid UTF-8 text"));
        }

        [Test]
        public void LegacyNestedJsonErrorPointsIntoTheString()
        {
            string legacy = "{\n    \"m_SerializableNodes\": [\n        {\n            \"typeInfo\": {\n                \"fullName\": \"UnityEditor.ShaderGraph.AddNode\"\n            },\n" +
                            "            \"JSONnodeData\": \"{\\n    \\\"m_GuidSerialized\\\": 12,\\n    \\\"m_Name\\\" \\\"Add\\\"\\n}\"\n        }\n    ]\n}";
            var e = Fails(legacy);
            NamesFileAndPlace(e, 7, 29);
            Assert.That(e.Problem, Is.EqualTo("expected ':' after member name \"m_Name\", found '\"' (line 3, column 14 of the JSON nested in that string)"));
        }

        [Test]
        public void TwentyMegabyteGraphReadsAndRoundTrips()
        {
            // A real graph grown to 20 MB: its node objects copied under fresh ids.
            var source = GraphDocument.Load(Corpus.PathOf("github-Christoffr-Unity_Shaders_Collection/Hologram.shadergraph"));
            var text = new StringBuilder(source.ToText());
            string nodeChunk = source.Nodes[0].Json.ToString();
            for (int i = 0; text.Length < 20_000_000; i++)
                text.Append(nodeChunk.Replace(source.Nodes[0].Id, i.ToString("x32"))).Append("\n\n");
            var document = GraphDocument.Parse(text.ToString(), File);
            Assert.That(document.UnownedObjects.Count, Is.GreaterThan(10000));
            Assert.That(document.ToText(), Is.EqualTo(text.ToString()));
        }

        [Test]
        public void TwentyMegabytesOfGarbage()
        {
            var bytes = Encoding.UTF8.GetBytes("{" + new string('\"', 1) + new string('x', 20_000_000));
            var e = Fails(bytes);
            Assert.That(e.Problem, Does.StartWith("expected a closing '\"' for this string"));
        }

        [Test]
        public void MissingFile()
        {
            var e = Assert.Throws<ShaderGraphFormatException>(() => GraphDocument.Load(Path.Combine(Path.GetTempPath(), Guid.NewGuid().ToString("N"), "none.shadergraph")))!;
            Assert.That(e.Problem, Does.StartWith("cannot be read"));
        }
    }

    internal static class ByteArrayExtensions
    {
        public static byte[] Concat(this byte[] a, byte[] b)
        {
            var result = new byte[a.Length + b.Length];
            Buffer.BlockCopy(a, 0, result, 0, a.Length);
            Buffer.BlockCopy(b, 0, result, a.Length, b.Length);
            return result;
        }
    }
}
