#nullable enable
using System;

namespace Polimi.ShaderEvo.Core.Evolution
{
    /// <summary>A <see cref="LookAlikeMeasure"/>'s name in files and commands.</summary>
    public static class LookAlikeMeasures
    {
        /// <summary>The measure as session files and <c>--look-alike-measure</c> spell it.</summary>
        public static string Name(LookAlikeMeasure measure) => measure switch
        {
            LookAlikeMeasure.TileDistance => "tile",
            LookAlikeMeasure.LargestLocalChange => "local",
            _ => throw new ArgumentOutOfRangeException(nameof(measure), measure, "the look-alike measure must be tile or local"),
        };

        /// <summary>The measure spelled <paramref name="name"/> (<see cref="Name"/>), or null.</summary>
        public static LookAlikeMeasure? FromName(string name) => name switch
        {
            "tile" => LookAlikeMeasure.TileDistance,
            "local" => LookAlikeMeasure.LargestLocalChange,
            _ => (LookAlikeMeasure?)null,
        };
    }
}
