#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The shader stages a slot can take part in (Unity's <c>m_StageCapability</c> flags).</summary>
    [Flags]
    public enum StageCapability
    {
        /// <summary>No stage recorded (old files).</summary>
        None = 0,
        /// <summary>The vertex stage.</summary>
        Vertex = 1,
        /// <summary>The fragment stage.</summary>
        Fragment = 2,
        /// <summary>Both stages.</summary>
        All = Vertex | Fragment,
    }
}
