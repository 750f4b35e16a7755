using System;
using System.IO;

namespace Polimi.ShaderEvo.Cli.Tests
{
    /// <summary>Runs <c>shaderevo</c> in process and captures what it prints.</summary>
    internal static class CliRunner
    {
        private static readonly object Gate = new object();

        public static (int Exit, string Out, string Error) Run(params string[] args)
        {
            lock (Gate)
            {
                var stdout = new StringWriter();
                var stderr = new StringWriter();
                var oldOut = Console.Out;
                var oldError = Console.Error;
                Console.SetOut(stdout);
                Console.SetError(stderr);
                try
                {
                    int exit = Program.Main(args);
                    return (exit, stdout.ToString(), stderr.ToString());
                }
                finally
                {
                    Console.SetOut(oldOut);
                    Console.SetError(oldError);
                }
            }
        }

        public static string LastLine(string text)
        {
            var lines = text.TrimEnd('\n', '\r').Split('\n');
            return lines[lines.Length - 1].TrimEnd('\r');
        }
    }
}
