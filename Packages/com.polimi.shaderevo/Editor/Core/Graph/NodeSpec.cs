#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Json;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>
    /// What a new node looks like: its type, title, slots and type-specific settings. The document
    /// writes the members every node has in the order Shader Graph 14 writes them, and gives the
    /// node and its slots new ids.
    /// </summary>
    public sealed class NodeSpec
    {
        /// <summary>Describes a node of type <paramref name="typeName"/> titled <paramref name="name"/>.</summary>
        public NodeSpec(string typeName, string name)
        {
            TypeName = typeName;
            Name = name;
        }

        /// <summary>The node's C# type (e.g. <c>UnityEditor.ShaderGraph.AddNode</c>).</summary>
        public string TypeName { get; }

        /// <summary>The node's title (<c>m_Name</c>).</summary>
        public string Name { get; }

        /// <summary>Serialization version; null means the type's latest (<see cref="SgVersions"/>).</summary>
        public int? SgVersion { get; set; }

        /// <summary>Left edge in the graph view.</summary>
        public float X { get; set; }

        /// <summary>Top edge in the graph view.</summary>
        public float Y { get; set; }

        /// <summary>Drawn width (0 lets Unity lay the node out).</summary>
        public float Width { get; set; }

        /// <summary>Drawn height (0 lets Unity lay the node out).</summary>
        public float Height { get; set; }

        /// <summary>Search synonyms Unity writes for the type (<c>synonyms</c>).</summary>
        public List<string> Synonyms { get; } = new List<string>();

        /// <summary><c>m_Precision</c>: 0 Inherit, 1 Single, 2 Half.</summary>
        public int Precision { get; set; }

        /// <summary><c>m_PreviewExpanded</c>.</summary>
        public bool PreviewExpanded { get; set; } = true;

        /// <summary><c>m_PreviewMode</c>: 0 Inherit, 1 2D, 2 3D.</summary>
        public int PreviewMode { get; set; }

        /// <summary>The slots in code order.</summary>
        public List<SlotSpec> Slots { get; } = new List<SlotSpec>();

        /// <summary>The type's own members after the common ones, in declaration order (for a block: <c>m_SerializedDescriptor</c>).</summary>
        public List<KeyValuePair<string, JsonNode>> Settings { get; } = new List<KeyValuePair<string, JsonNode>>();

        /// <summary>For a block node, the context it goes into; null for other nodes.</summary>
        public ShaderStage? BlockStage { get; set; }
    }
}
