#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace Polimi.ShaderEvo.Core.Tests.Support
{
    /// <summary>
    /// Just enough of Unity's YAML to check a scene or material without Unity: the documents
    /// (<c>--- !u!classID &amp;fileID</c>) and the object references (<c>{fileID: N}</c>, or with a guid and type
    /// for another asset). Line-based on purpose: the tests also run in Unity, where no YAML library is at hand.
    /// </summary>
    public sealed class UnityYamlFile
    {
        private static readonly Regex Header = new Regex(@"^--- !u!(\d+) &(-?\d+)( stripped)?$");
        private static readonly Regex Reference = new Regex(@"\{fileID: (-?\d+)(?:, guid: ([0-9a-f]{32}), type: (\d+))?\}");

        private UnityYamlFile(string path) => Path = path;

        /// <summary>The file read.</summary>
        public string Path { get; }

        /// <summary>The lines before the first document (Unity writes the %YAML and %TAG directives there).</summary>
        public List<string> Preamble { get; } = new List<string>();

        /// <summary>The documents in file order.</summary>
        public List<Document> Documents { get; } = new List<Document>();

        /// <summary>Lines that look like a document header but are not one Unity writes.</summary>
        public List<string> MalformedHeaders { get; } = new List<string>();

        /// <summary>Every object reference in the file, in order.</summary>
        public IEnumerable<(Document In, long FileId, string? Guid)> References()
        {
            foreach (var document in Documents)
                foreach (var line in document.Lines)
                    foreach (Match match in Reference.Matches(line))
                        yield return (document, long.Parse(match.Groups[1].Value), match.Groups[2].Success ? match.Groups[2].Value : null);
        }

        /// <summary>How many times "guid: " occurs in the documents (a reference wrapped over two lines would escape <see cref="References"/>).</summary>
        public int GuidMentions()
        {
            int count = 0;
            foreach (var document in Documents)
                foreach (var line in document.Lines)
                    count += Regex.Matches(line, "guid: ").Count;
            return count;
        }

        /// <summary>Reads <paramref name="path"/>.</summary>
        public static UnityYamlFile Read(string path)
        {
            var file = new UnityYamlFile(path);
            Document? current = null;
            foreach (var line in File.ReadAllLines(path))
            {
                if (line.StartsWith("---", StringComparison.Ordinal))
                {
                    var match = Header.Match(line);
                    if (!match.Success)
                    {
                        file.MalformedHeaders.Add(line);
                        continue;
                    }
                    current = new Document(int.Parse(match.Groups[1].Value), long.Parse(match.Groups[2].Value));
                    file.Documents.Add(current);
                }
                else if (current == null) file.Preamble.Add(line);
                else
                {
                    // The first line of a document names the object's type ("GameObject:").
                    if (current.TypeName == null) current.TypeName = line.TrimEnd(':');
                    current.Lines.Add(line);
                }
            }
            return file;
        }

        /// <summary>One serialized object.</summary>
        public sealed class Document
        {
            /// <summary>A document with its header's class ID and file ID.</summary>
            public Document(int classId, long fileId)
            {
                ClassId = classId;
                FileId = fileId;
            }

            /// <summary>Unity's class ID (1 GameObject, 4 Transform, 114 MonoBehaviour, ...).</summary>
            public int ClassId { get; }

            /// <summary>The object's local ID in the file.</summary>
            public long FileId { get; }

            /// <summary>The type name on the document's first line.</summary>
            public string? TypeName { get; set; }

            /// <summary>The document's lines after the header.</summary>
            public List<string> Lines { get; } = new List<string>();

            /// <summary>The value of the top-level field <paramref name="name"/> (two spaces in), or null.</summary>
            public string? Field(string name)
            {
                string prefix = "  " + name + ": ";
                foreach (var line in Lines)
                    if (line.StartsWith(prefix, StringComparison.Ordinal)) return line.Substring(prefix.Length);
                return null;
            }
        }
    }
}
