#nullable enable
using System;
using System.Text;

namespace Polimi.ShaderEvo.Core
{
    /// <summary>
    /// The one error a Shader Graph file can raise when it is not what the format expects. Its
    /// message names the file, where in it the problem is (line and column, or the object id),
    /// and what was expected there.
    /// </summary>
    public sealed class ShaderGraphFormatException : Exception
    {
        /// <summary>Creates the error; <paramref name="line"/> and <paramref name="column"/> are 1-based, 0 when unknown.</summary>
        public ShaderGraphFormatException(string file, string problem, int line = 0, int column = 0, string? objectId = null, Exception? inner = null)
            : base(Compose(file, problem, line, column, objectId), inner)
        {
            File = file;
            Problem = problem;
            Line = line;
            Column = column;
            ObjectId = objectId;
        }

        /// <summary>The file (or other origin) the text came from.</summary>
        public string File { get; }

        /// <summary>What is wrong and what was expected, without the location.</summary>
        public string Problem { get; }

        /// <summary>1-based line of the problem in the file, 0 when it is not tied to a position.</summary>
        public int Line { get; }

        /// <summary>1-based column of the problem, 0 when unknown.</summary>
        public int Column { get; }

        /// <summary>The id of the object the problem is in, when known.</summary>
        public string? ObjectId { get; }

        private static string Compose(string file, string problem, int line, int column, string? objectId)
        {
            var text = new StringBuilder(file);
            if (line > 0)
            {
                text.Append(':').Append(line);
                if (column > 0) text.Append(':').Append(column);
            }
            text.Append(": ");
            if (objectId != null) text.Append("object ").Append(objectId).Append(": ");
            text.Append(problem);
            return text.ToString();
        }
    }
}
