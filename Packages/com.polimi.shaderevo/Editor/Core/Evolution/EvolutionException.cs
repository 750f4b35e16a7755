#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// A request the session cannot carry out (unknown id, bad setting, nothing to undo, a damaged
    /// session folder); the message says what and where, for the user.
    /// </summary>
    public sealed class EvolutionException : Exception
    {
        /// <summary>Creates the error.</summary>
        public EvolutionException(string message, Exception? inner = null) : base(message, inner) { }
    }
}
