#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>The one place a <see cref="SessionMode"/> becomes an algorithm, and its name in files and commands.</summary>
    public static class BreedingSchemes
    {
        /// <summary>
        /// The scheme of <paramref name="mode"/> with <paramref name="catalog"/>'s nodes: offspring pass
        /// <paramref name="lookCheck"/> too when given, the steady state's are pre-screened by <paramref name="screen"/> when
        /// given (and the settings ask for it), and the baseline grafts from <paramref name="library"/> (the session's seeds).
        /// </summary>
        public static IBreedingScheme For(SessionMode mode, NodeCatalog catalog, IOffspringFilter? lookCheck, Func<IReadOnlyList<GraphDocument>> library, IOffspringScreen? screen = null)
        {
            var steady = new SteadyScheme(catalog, lookCheck, screen);
            return mode switch
            {
                SessionMode.Steady => steady,
                SessionMode.Baseline => new BaselineScheme(catalog, steady, library),
                _ => throw new ArgumentOutOfRangeException(nameof(mode), mode, "the mode must be steady or baseline"),
            };
        }

        /// <summary>What is wrong with <paramref name="settings"/> for the scheme of their mode (<see cref="IBreedingScheme.Problems"/>).</summary>
        public static IReadOnlyList<string> Problems(EvolutionSettings settings) =>
            For(settings.Mode, NodeCatalog.Default, null, Array.Empty<GraphDocument>).Problems(settings);

        /// <summary>
        /// The strength a new session of <paramref name="mode"/> runs at unless told: ShaderEvo's default (Medium,
        /// which changes every block), and Low for the baseline, the original's (its window's <c>Awake</c>).
        /// </summary>
        public static MutationStrength DefaultStrength(SessionMode mode) => mode == SessionMode.Baseline ? MutationStrength.Low : MutationStrength.Medium;

        /// <summary>A mode as session files and <c>shaderevo init --mode</c> spell it.</summary>
        public static string Name(SessionMode mode) => mode switch
        {
            SessionMode.Steady => "steady",
            SessionMode.Baseline => "baseline",
            _ => throw new ArgumentOutOfRangeException(nameof(mode), mode, "the mode must be steady or baseline"),
        };

        /// <summary>The mode spelled <paramref name="name"/> (<see cref="Name"/>), or null.</summary>
        public static SessionMode? FromName(string name) => name switch
        {
            "steady" => SessionMode.Steady,
            "baseline" => SessionMode.Baseline,
            _ => (SessionMode?)null,
        };
    }
}
