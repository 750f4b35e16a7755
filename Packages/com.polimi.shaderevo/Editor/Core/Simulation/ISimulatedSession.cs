#nullable enable
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Simulation
{
    /// <summary>What a simulated user can do with a session, in memory: see the tiles, vote, save, go on.</summary>
    public interface ISimulatedSession
    {
        /// <summary>The tiles on the screen, in order.</summary>
        IReadOnlyList<Individual> Members { get; }

        /// <summary>Steps (generations) taken.</summary>
        int Step { get; }

        /// <summary>Whether the session has a thumbs down (the original tool only marks).</summary>
        bool TakesDownVotes { get; }

        /// <summary>A thumbs up (in the baseline: a mark, for this generation).</summary>
        void Up(int id);

        /// <summary>A thumbs down.</summary>
        void Down(int id);

        /// <summary>Saves a member as an elite (in ShaderEvo it is then never removed).</summary>
        void Save(int id);

        /// <summary>The next step: with <paramref name="parents"/> (two member ids) the user's choice, else the session's own rule.</summary>
        /// <exception cref="EvolutionException">The step could not be taken.</exception>
        void Next(IReadOnlyList<int>? parents);
    }
}
