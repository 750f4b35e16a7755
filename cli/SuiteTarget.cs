using System;
using System.Collections.Generic;
using System.Globalization;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary>How a suite target was found.</summary>
    internal enum TargetKind
    {
        /// <summary>Another graph of the seed's project: a real look, maybe out of reach.</summary>
        SameProject,

        /// <summary>The seed after random edits of one mode's operators: reachable by construction.</summary>
        Edited,
    }

    /// <summary>One target of the suite, with the seed it is evolved from and how far apart the two look.</summary>
    internal sealed class SuiteTarget
    {
        private readonly byte[] bytes;

        /// <summary>A target of <paramref name="project"/> for <paramref name="seed"/> (relative to the corpus files folder).</summary>
        public SuiteTarget(TargetKind kind, string project, string seed, string name, GraphDocument graph, double distance,
            int edits = 0, SessionMode? madeBy = null, int editRng = 0, IReadOnlyList<string>? operations = null)
        {
            Kind = kind;
            Project = project;
            Seed = seed;
            Name = name;
            Graph = graph;
            bytes = graph.ToBytes();
            Distance = distance;
            Edits = edits;
            MadeBy = madeBy;
            EditRng = editRng;
            Operations = operations ?? Array.Empty<string>();
        }

        /// <summary>Same-project or edited.</summary>
        public TargetKind Kind { get; }

        /// <summary>The project's folder under files/: the unit the statistics resample.</summary>
        public string Project { get; }

        /// <summary>The seed, relative to files/.</summary>
        public string Seed { get; }

        /// <summary>The target's graph relative to files/ (same-project), or the name it is written under (edited).</summary>
        public string Name { get; }

        /// <summary>The target's graph (read it from one thread; sessions run at once each take a <see cref="Copy"/>).</summary>
        public GraphDocument Graph { get; }

        /// <summary>A copy of the graph of its own, for a session run beside others (a document is not for several threads).</summary>
        public GraphDocument Copy() => GraphDocument.FromBytes(bytes, Name);

        /// <summary>The distance between the seed's preview and the target's as the simulated user sees it.</summary>
        public double Distance { get; }

        /// <summary>The random edits that made it (0 for a same-project target).</summary>
        public int Edits { get; }

        /// <summary>Whose operators made the edits (null for a same-project target).</summary>
        public SessionMode? MadeBy { get; }

        /// <summary>The seed of the edits' own random generator.</summary>
        public int EditRng { get; }

        /// <summary>What each edit did.</summary>
        public IReadOnlyList<string> Operations { get; }

        /// <summary>The kind as the tables spell it.</summary>
        public string KindName => KindNames(Kind);

        /// <summary>A kind as the tables spell it.</summary>
        public static string KindNames(TargetKind kind) => kind == TargetKind.Edited ? "edited" : "same-project";

        /// <inheritdoc />
        public override string ToString() => $"{Seed} -> {Name} ({Distance.ToString("0.000", CultureInfo.InvariantCulture)})";
    }
}
