#nullable enable
namespace Polimi.ShaderEvo.Core.Graph
{
    /// <summary>The result of a round trip of one file.</summary>
    public sealed class RoundTripResult
    {
        internal RoundTripResult(string path, RoundTripOutcome outcome, string detail)
        {
            Path = path;
            Outcome = outcome;
            Detail = detail;
        }

        /// <summary>The file.</summary>
        public string Path { get; }

        /// <summary>Identical, changed or unreadable.</summary>
        public RoundTripOutcome Outcome { get; }

        /// <summary>Empty when identical; the first differing line when changed; the error when unreadable.</summary>
        public string Detail { get; }
    }
}
