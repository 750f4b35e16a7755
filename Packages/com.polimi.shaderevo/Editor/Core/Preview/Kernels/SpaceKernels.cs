#nullable enable
using System;
using System.Collections.Generic;

namespace Polimi.ShaderEvo.Core.Preview.Kernels
{
    /// <summary>Matrix and coordinate-space nodes: Transform, Transformation Matrix, the matrix nodes and View Vector.</summary>
    internal static class SpaceKernels
    {
        public static void Register(Dictionary<string, Action<KernelContext>> kernels)
        {
        }
    }
}
