#nullable enable
using System.Runtime.CompilerServices;

// The tests check internal tables (e.g. the members every node has) against real files; the
// attribute lives in source so that Unity's compilation grants the same access as the .NET build.
[assembly: InternalsVisibleTo("Polimi.ShaderEvo.Core.Tests")]

// The breed benchmark rebuilds an open session's population for every step it measures, fingerprints known.
[assembly: InternalsVisibleTo("ShaderEvo.Bench")]
