#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>One end of an edge: a node id and the id of a slot on that node.</summary>
    public readonly struct SlotReference : IEquatable<SlotReference>
    {
        /// <summary>Creates a reference.</summary>
        public SlotReference(string nodeId, int slotId)
        {
            NodeId = nodeId;
            SlotId = slotId;
        }

        /// <summary>The node's id.</summary>
        public string NodeId { get; }

        /// <summary>The slot's id within the node.</summary>
        public int SlotId { get; }

        /// <inheritdoc />
        public bool Equals(SlotReference other) => SlotId == other.SlotId && string.Equals(NodeId, other.NodeId, StringComparison.Ordinal);

        /// <inheritdoc />
        public override bool Equals(object? obj) => obj is SlotReference other && Equals(other);

        /// <inheritdoc />
        public override int GetHashCode() => unchecked((NodeId?.GetHashCode() ?? 0) * 397 ^ SlotId);

        /// <inheritdoc />
        public override string ToString() => $"{NodeId}:{SlotId}";
    }
}
