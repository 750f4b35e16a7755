#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>Starts an in-memory session of either mode, so a simulation of each is set up the same way.</summary>
    public static class SimulatedSessions
    {
        /// <summary>
        /// The strength a mode runs at unless told: ShaderEvo's default (Medium, which changes every block),
        /// and High for the baseline, the only strength at which the original's grafts reach Base Color and its noise swap applies.
        /// </summary>
        public static MutationStrength DefaultStrength(SessionMode mode) => mode == SessionMode.Baseline ? MutationStrength.High : MutationStrength.Medium;

        /// <summary>
        /// A session of <paramref name="mode"/> from <paramref name="seeds"/> with <paramref name="settings"/>, drawing from
        /// <paramref name="random"/>; the baseline grafts from <paramref name="library"/>, the steady mode's preview check renders with <paramref name="judge"/>.
        /// </summary>
        /// <exception cref="EvolutionException">Bad settings or seeds.</exception>
        public static ISimulatedSession Start(SessionMode mode, EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds,
            IReadOnlyList<GraphDocument> library, PreviewJudge judge, Random random, NodeCatalog? catalog = null)
        {
            catalog ??= NodeCatalog.Default;
            var problems = settings.Problems();
            if (problems.Count > 0) throw new EvolutionException("bad settings: " + string.Join("; ", problems));
            return mode == SessionMode.Baseline
                ? (ISimulatedSession)new BaselineSession(catalog, settings, seeds, library, random)
                : new SteadySession(catalog, settings, seeds, judge, random);
        }
    }
}
