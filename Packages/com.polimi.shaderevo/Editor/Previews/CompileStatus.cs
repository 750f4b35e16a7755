#nullable enable
namespace Polimi.ShaderEvo.Editor.Previews
{
    /// <summary>Where an individual's shader stands on its way to a GPU preview.</summary>
    internal enum CompileStatus
    {
        /// <summary>Unity is still importing or compiling it: the tile keeps its instant picture.</summary>
        Waiting,

        /// <summary>It has no errors so far: a render may be tried (and kept when nothing compiled meanwhile).</summary>
        Renderable,

        /// <summary>Unity reports errors for it: the tile is marked and the individual replaced.</summary>
        Broken,

        /// <summary>The project cannot make this shader at all (no Shader Graph, no pipeline it runs on): no replacement would do better.</summary>
        Unavailable,
    }
}
