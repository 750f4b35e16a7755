#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// Where a session keeps its state and graphs: a folder on disk (<see cref="SessionStore"/>), or memory
    /// for a simulated user (<see cref="MemorySessionStore"/>). An action is committed by one
    /// <see cref="Commit"/> or <see cref="WriteState"/>; the other calls prepare it or tidy after it.
    /// </summary>
    internal interface ISessionStore
    {
        /// <summary>The session folder (full path; for a store in memory, the name it goes by).</summary>
        string Folder { get; }

        /// <summary>Called before every change on disk, with what it is about to do (tests interrupt sessions here).</summary>
        Action<string>? BeforeChange { get; set; }

        /// <summary>Takes the session's one-writer lock, for one action from reading to commit (<see cref="SessionLock"/>).</summary>
        /// <exception cref="EvolutionException">Another writer holds it past the wait.</exception>
        IDisposable Lock();

        /// <summary>The revision of the committed state (<see cref="SessionState.Revision"/>): another writer committed when it is not the one read.</summary>
        long RevisionOnDisk();

        /// <summary>The graph file of member <paramref name="id"/>.</summary>
        string LivingPath(int id);

        /// <summary>Commits <paramref name="state"/>, counting one more revision.</summary>
        void WriteState(SessionState state);

        /// <summary>Keeps the graphs of new members, then commits <paramref name="state"/> that names them.</summary>
        void Commit(SessionState state, IEnumerable<Individual> added);

        /// <summary>Keeps a removed individual's graph aside, for undo.</summary>
        void Retire(int id);

        /// <summary>Brings a removed individual's graph back among the members (before the commit of an undo).</summary>
        void Restore(int id);

        /// <summary>Drops every copy of an individual that no longer exists (undone offspring).</summary>
        void Forget(int id);

        /// <summary>Drops the copy kept aside of a restored member.</summary>
        void DropHistoryCopy(int id);

        /// <summary>The graph of recorded individual <paramref name="id"/>, a member's or a removed one's.</summary>
        /// <exception cref="EvolutionException">It is not there, or cannot be read.</exception>
        GraphDocument LoadRecord(int id);

        /// <summary>The committed state, with the members' graphs loaded.</summary>
        /// <exception cref="EvolutionException">It cannot be read.</exception>
        SessionState Read();

        /// <summary>The graph file of variant <paramref name="variant"/> (from 1) of the refine strip shown.</summary>
        string StripPath(int variant);

        /// <summary>
        /// Writes the refine strip shown, <paramref name="strip"/> (none when no refine is open), over the one before: files derived
        /// from the committed state, for Unity and a person to look at, written after the commit.
        /// </summary>
        void WriteStrip(IReadOnlyList<GraphDocument> strip);

        /// <summary>
        /// Keeps <paramref name="graph"/>, member <paramref name="id"/>'s, as a new <c>.shadergraph</c> in
        /// <paramref name="folder"/> under a name no file has there; returns its path.
        /// </summary>
        string SaveElite(int id, string folder, GraphDocument graph);
    }
}
