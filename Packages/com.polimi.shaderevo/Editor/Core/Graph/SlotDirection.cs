#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>Which way data flows through a slot (Unity's <c>m_SlotType</c>).</summary>
    public enum SlotDirection
    {
        /// <summary>An input (<c>m_SlotType</c> 0): at most one edge ends here.</summary>
        Input = 0,
        /// <summary>An output (<c>m_SlotType</c> 1): edges may fan out from here.</summary>
        Output = 1,
    }
}
