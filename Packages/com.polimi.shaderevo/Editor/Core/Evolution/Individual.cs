#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Genome;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Operators;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>
    /// One member of the population: its graph, where it came from (parents, the operations that made
    /// it, the step it was born in), the user's votes, and whether it was saved as an elite. Its record
    /// outlives it, for lineage.
    /// </summary>
    public sealed class Individual
    {
        private readonly List<string> savedTo = new List<string>();
        private readonly List<int> savedAt = new List<int>();
        private GraphDocument? document;
        private GraphFingerprint? view;

        /// <summary>Creates an individual (its votes start at zero).</summary>
        public Individual(int id, GraphDocument? document, IReadOnlyList<int> parents, IReadOnlyList<string> operations, int born)
        {
            if (id < 1) throw new ArgumentOutOfRangeException(nameof(id), "ids start at 1");
            Id = id;
            Document = document;
            Parents = parents ?? throw new ArgumentNullException(nameof(parents));
            Operations = operations ?? throw new ArgumentNullException(nameof(operations));
            Born = born;
        }

        /// <summary>The id, unique in its session and never reused.</summary>
        public int Id { get; }

        /// <summary>The graph; null for a record whose individual is no longer in the population.</summary>
        public GraphDocument? Document
        {
            get => document;
            internal set
            {
                document = value;
                view = null;
            }
        }

        /// <summary>What the graph computes (<see cref="GraphFingerprint"/>), computed once; offspring must differ from every member's.</summary>
        /// <exception cref="InvalidOperationException">The individual is no longer in the population (its graph is not loaded).</exception>
        public string Fingerprint => View.Graph;

        /// <summary>
        /// The fingerprints of the graph as breeding starts from it and of its parts, computed once:
        /// breeding makes them for each offspring, and crossover reads a parent's subtrees from them (the
        /// graph is never edited). For a graph older than Shader Graph 14 they are of its Unity 2022.3
        /// re-save (<see cref="GraphEdits.AsUnityWrites"/>), which every offspring of it is, so an
        /// offspring that only re-saves it is a copy, and its copies need not re-save it again.
        /// </summary>
        internal GraphFingerprint View
        {
            get => view ??= new GraphFingerprint(GraphEdits.AsUnityWrites(Document ?? throw new InvalidOperationException($"{this} is no longer in the population")));
            set => view = value;
        }

        /// <summary>
        /// Its constant ranges when its scheme keeps them (the baseline, <see cref="ConstantGenes"/>), else null.
        /// They stay with its record, so an undo that brings it back brings them back.
        /// </summary>
        public ConstantGenes? Genes { get; internal set; }

        /// <summary>The ids of the parents (none for seeds and random individuals, one for a seed's variant, two for offspring).</summary>
        public IReadOnlyList<int> Parents { get; }

        /// <summary>What made it: the crossover and mutation records, one readable line each.</summary>
        public IReadOnlyList<string> Operations { get; }

        /// <summary>The step it was born in (0 for the first population).</summary>
        public int Born { get; }

        /// <summary>Thumbs up received since the last clear.</summary>
        public int Ups { get; internal set; }

        /// <summary>Thumbs down received since the last clear.</summary>
        public int Downs { get; internal set; }

        /// <summary>The score tournament selection compares: ups minus downs.</summary>
        public int Score => Ups - Downs;

        /// <summary>Where it was saved as an elite (relative to the session folder when possible); saved individuals are never removed.</summary>
        public IReadOnlyList<string> SavedTo => savedTo;

        /// <summary>Whether it was saved as an elite (and is so protected from removal).</summary>
        public bool Saved => savedTo.Count > 0;

        /// <summary>The steps whose screens it was saved on, one per save whose step is known (sessions from before this was kept have none).</summary>
        public IReadOnlyList<int> SavedAt => savedAt;

        internal void AddSavedTo(string path) => savedTo.Add(path);

        /// <summary>Records a save of it made on the screen of step <paramref name="step"/>.</summary>
        internal void AddSavedAt(int step) => savedAt.Add(step);

        /// <summary>Applies a vote.</summary>
        public void Rate(Vote vote)
        {
            switch (vote)
            {
                case Vote.Up: Ups++; break;
                case Vote.Down: Downs++; break;
                default: Ups = 0; Downs = 0; break;
            }
        }

        /// <summary>What the operators see of it as a parent.</summary>
        internal ParentGraph AsParent() => new ParentGraph(Id, Document ?? throw new InvalidOperationException($"{this} is no longer in the population"), () => View, Genes);

        /// <inheritdoc />
        public override string ToString() => "#" + Id;
    }
}
