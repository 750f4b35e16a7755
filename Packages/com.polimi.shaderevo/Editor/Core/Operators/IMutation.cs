#nullable enable
namespace Polimi.ShaderEvo.Core.Operators
{
    /// <summary>One kind of mutation. It changes the graph in place and says what it did.</summary>
    public interface IMutation
    {
        /// <summary>A short name (<c>change preset</c>).</summary>
        string Name { get; }

        /// <summary>
        /// Applies the mutation once; returns a line a person can read, or null when the graph offers
        /// nothing to mutate, leaving it computing what it did (an attempt may leave the file's object
        /// or edge order as Unity would save it, nothing more).
        /// </summary>
        string? Apply(MutationContext context);
    }
}
