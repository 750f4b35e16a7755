#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// What a session's algorithm does (chosen once, from its <see cref="SessionMode"/>, by
    /// <see cref="BreedingSchemes.For"/>): how it starts a population, how it breeds a step, what it
    /// keeps per individual, and what the user's choices and votes mean to it.
    /// </summary>
    public interface IBreedingScheme
    {
        /// <summary>The mode this scheme runs.</summary>
        SessionMode Mode { get; }

        /// <summary>How many parents a user chooses for a step.</summary>
        ParentChoice ParentChoice { get; }

        /// <summary>Whether a thumbs down changes what the scheme does next (the baseline's only cancels a thumbs up).</summary>
        bool TakesDownVotes { get; }

        /// <summary>Whether every individual carries constant ranges (<see cref="Individual.Genes"/>).</summary>
        bool KeepsRanges { get; }

        /// <summary>What is wrong with <paramref name="settings"/> for this scheme, one line each (empty when they can be used).</summary>
        IReadOnlyList<string> Problems(EvolutionSettings settings);

        /// <summary>The first population, from <paramref name="seeds"/> (multi-JSON, with the names to record) or at random, and its outcome (step 0).</summary>
        /// <exception cref="EvolutionException">Bad settings or seeds, or only copies could be bred.</exception>
        (Population Population, StepOutcome Outcome) Start(EvolutionSettings settings, IReadOnlyList<(GraphDocument Document, string Name)> seeds, Random random);

        /// <summary>
        /// One step into <paramref name="population"/>: the parents are <paramref name="chosen"/> (member ids, as
        /// <see cref="ParentChoice"/> says) or, when null, the scheme's own choice from the votes.
        /// </summary>
        /// <exception cref="EvolutionException">Bad settings or parents, no room, or only copies could be bred.</exception>
        StepOutcome Breed(Population population, EvolutionSettings settings, IReadOnlyList<int>? chosen, Random random);

        /// <summary>
        /// Replaces member <paramref name="id"/>, whose shader Unity could not compile, by one new offspring in its
        /// place: of its own two parents when both are still members, else of a tournament's. A saved elite is never replaced.
        /// </summary>
        /// <exception cref="EvolutionException">It cannot be replaced.</exception>
        StepOutcome ReplaceBroken(Population population, EvolutionSettings settings, int id, Random random);

        /// <summary>
        /// The mutator this scheme's offspring get under <paramref name="settings"/>; an offspring of no parents gets
        /// as many mutations as it is told (the benchmark edits targets with it). Its offspring carry constant
        /// ranges when <see cref="KeepsRanges"/>.
        /// </summary>
        IMutator Mutator(EvolutionSettings settings);
    }
}
