using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using BenchmarkDotNet.Attributes;
using Polimi.ShaderEvo.Core.Catalog;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Graph;
using Polimi.ShaderEvo.Core.Preference;
using Polimi.ShaderEvo.Core.Preview;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Bench
{
    /// <summary>
    /// One steady step with the look check, pre-screened by the preference model at K = 4 (eight candidates for two
    /// offspring, each through the filters, ranked by the model refitted to the session's preferences) against the same
    /// step unscreened, on a session of 8 whose votes (a user who likes bright tiles) have made the model confident.
    /// The window's caches are warm, as in an open session: members' previews and features are known; each step's
    /// candidates are new, so their previews are rendered (a fresh judge and screen per iteration, warmed on the members).
    /// Each iteration measures the same <see cref="Draws"/> steps, one per random draw, so runs compare the same work.
    /// Seeds: a small, the median and the largest corpus shader graph.
    /// </summary>
    [MemoryDiagnoser]
    public class ScreenBenchmarks
    {
        private const int K = 4;
        private const int Draws = 4;
        private PreviewJudge judge = new PreviewJudge();
        private readonly EvolutionSettings screened = new EvolutionSettings { PopulationSize = 8, Steady = { Screen = K } };
        private EvolutionSettings unscreened = new EvolutionSettings();
        private EvolutionSession session = null!;
        private SteadyScheme scheme = null!;

        /// <summary>Corpus seed, relative to <c>shared/corpus/files</c>.</summary>
        [Params(
            "github-daniel-ilett-shader-graph-basics-2022-3/FresnelHighlight.shadergraph",
            "github-Christoffr-Unity_Shaders_Collection/Simple Force Field Random Noise.shadergraph",
            "github-KhronosGroup-UnityGLTF/PBRGraph.shadergraph")]
        public string Seed { get; set; } = "";

        /// <summary>A session of the seed voted on until the model screens, and a scheme whose screen reads its history.</summary>
        [GlobalSetup]
        public void Setup()
        {
            string path = Path.Combine(DocumentBenchmarks.FindCorpus(), Seed);
            session = EvolutionSession.InMemory("bench", screened, new[] { (GraphDocument.Load(path), Seed) }, judge);
            for (int step = 0; ; step++)
            {
                var ranked = session.Members.OrderByDescending(Brightness).ThenBy(m => m.Id).ToList();
                session.Rate(ranked[0].Id, Vote.Up);
                session.Rate(ranked[1].Id, Vote.Up);
                session.Rate(ranked[ranked.Count - 1].Id, Vote.Down);
                if (session.Screening.Confidence!.Open) break;
                if (step == 12) throw new InvalidOperationException($"{Seed}: the model never screened ({session.Screening})");
                session.Breed();
            }
            IterationSetup();
            var check = Fresh();
            if (!scheme.Breed(check, screened, null, new Random(1)).Added.All(id => check.Member(id)!.Operations.Last().StartsWith("chosen by the preference model", StringComparison.Ordinal)))
                throw new InvalidOperationException($"{Seed}: the screened step was not screened");
            unscreened = screened.Clone();
            unscreened.Steady.Screen = null;
        }

        /// <summary>A judge and a screen knowing the members' previews and features only, as the open session's do.</summary>
        [IterationSetup]
        public void IterationSetup()
        {
            judge = new PreviewJudge();
            var history = session.Screens;
            var screen = new PreferenceScreen(judge, () => history, session.Store.LoadRecord);
            scheme = new SteadyScheme(NodeCatalog.Default, judge, screen);
            foreach (var member in session.Members) judge.Preview(member.Document!, member.Fingerprint);
            screen.Confidence(Fresh());
        }

        private double Brightness(Individual member)
        {
            var image = judge.Preview(member.Document!, member.Fingerprint);
            double sum = 0;
            for (int p = 0; p < image.Width * image.Height; p++) sum += image.Pixels[p * 4] + image.Pixels[p * 4 + 1] + image.Pixels[p * 4 + 2];
            return sum;
        }

        /// <summary>The session's population, rebuilt for every step measured (members with their graphs, votes and fingerprints; removed ones as records).</summary>
        private Population Fresh()
        {
            var population = new Population(session.Step);
            foreach (var member in session.Members)
                population.Add(new Individual(member.Id, member.Document, member.Parents, member.Operations, member.Born) { View = member.View, Ups = member.Ups, Downs = member.Downs });
            foreach (var record in session.Records.Where(r => population.Member(r.Id) == null))
                population.AddRecord(new Individual(record.Id, null, record.Parents, record.Operations, record.Born));
            return population;
        }

        private int Steps(EvolutionSettings settings)
        {
            int added = 0;
            for (int draw = 1; draw <= Draws; draw++) added += scheme.Breed(Fresh(), settings, null, new Random(draw)).Added.Count;
            return added;
        }

        /// <summary>The step unscreened: two offspring, each the first attempt through the copy, validity and look checks.</summary>
        [Benchmark(Baseline = true, OperationsPerInvoke = Draws)]
        public int Unscreened() => Steps(unscreened);

        /// <summary>The step screened at K = 4: eight candidates through the same checks, the model refitted and the best two shown.</summary>
        [Benchmark(OperationsPerInvoke = Draws)]
        public int Screened() => Steps(screened);
    }
}
