#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Preview.Kernels
{
    /// <summary>Texture, sampler, gradient and scene nodes: sampling through the preview's textures, Unity's defaults without an image.</summary>
    internal static class TextureKernels
    {
        public static void Register(Dictionary<string, Action<KernelContext>> kernels)
        {
        }
    }
}
