#nullable enable
namespace Polimi.ShaderEvo.Core.Window
{
    /// <summary>The window's actions (the toolbar's, and a tile's "More like this"), whose enabled state the model decides (<see cref="WindowModel.IsEnabled"/>).</summary>
    public enum WindowAction
    {
        /// <summary>Breed from the selected members (two parents; in the baseline mode, the marks).</summary>
        BreedSelected,

        /// <summary>Breed by the scheme's own choice (tournament; in the baseline mode, the thumbs up).</summary>
        Breed,

        /// <summary>"More like this" on a tile: the step's offspring are all mutated copies of that one member (steady mode; a button on each tile).</summary>
        MoreLikeThis,

        /// <summary>Take the last step back.</summary>
        Undo,

        /// <summary>Save the selected members as elites.</summary>
        SaveSelected,

        /// <summary>Open the selected members' graphs in Shader Graph.</summary>
        OpenInShaderGraph,

        /// <summary>Select the selected members' graphs in the Project window.</summary>
        ShowInProject,

        /// <summary>Stop the GPU previews still queued or compiling.</summary>
        CancelPreviews,

        /// <summary>Close the refine, keeping its last picked variant in the tile's place.</summary>
        FinishRefine,

        /// <summary>Close the refine, changing nothing.</summary>
        CancelRefine,
    }
}
