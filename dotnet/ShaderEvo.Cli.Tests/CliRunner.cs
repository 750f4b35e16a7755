using System;
using System.IO;
using NUnit.Framework;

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

        /// <summary>Runs <c>shaderevo</c> with <paramref name="args"/>, which must succeed.</summary>
        public static (int Exit, string Out, string Error) Ok(params string[] args)
        {
            var result = Run(args);
            Assert.That(result.Exit, Is.EqualTo(0), $"shaderevo {string.Join(" ", args)}: {result.Error}");
            return result;
        }

        /// <summary>Runs <c>shaderevo</c> with <paramref name="args"/>, which must fail; returns what it printed as the error.</summary>
        public static string Fails(params string[] args)
        {
            var (exit, output, error) = Run(args);
            Assert.That(exit, Is.Not.EqualTo(0), $"shaderevo {string.Join(" ", args)} should fail: {output}");
            return error;
        }

        public static string LastLine(string text)
        {
            var lines = text.TrimEnd('\n', '\r').Split('\n');
            return lines[lines.Length - 1].TrimEnd('\r');
        }
    }
}
