#nullable enable
namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>The kinds of JSON value.</summary>
    public enum JsonKind
    {
        /// <summary>An object with ordered members.</summary>
        Object,
        /// <summary>An array.</summary>
        Array,
        /// <summary>A string.</summary>
        String,
        /// <summary>A number, kept as its lexeme.</summary>
        Number,
        /// <summary>The literal true.</summary>
        True,
        /// <summary>The literal false.</summary>
        False,
        /// <summary>The literal null.</summary>
        Null,
    }
}
