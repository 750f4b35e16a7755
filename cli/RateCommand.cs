using System;
using System.CommandLine;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Session;

namespace Polimi.ShaderEvo.Cli
{
    /// <summary><c>shaderevo rate DIR ID up|down|clear</c>: a thumbs up or down, or clearing the votes.</summary>
    internal static class RateCommand
    {
        public static Command Create()
        {
            var folder = ListCommand.SessionFolder();
            var id = new Argument<string>("ID") { Description = "The member to rate" };
            var vote = new Argument<string>("VOTE") { Description = "up, down or clear" };
            vote.AcceptOnlyFromAmong("up", "down", "clear");
            var command = new Command("rate", "Give a member a thumbs up or down (its score is ups minus downs), or clear its votes.") { folder, id, vote };
            command.SetAction(result => SessionOptions.Guard(() =>
            {
                var session = EvolutionSession.Open(result.GetValue(folder)!);
                int which = SessionOptions.ParseId(result.GetValue(id)!);
                var value = result.GetValue(vote) switch { "up" => Vote.Up, "down" => Vote.Down, _ => Vote.Clear };
                session.Rate(which, value);
                Console.WriteLine($"#{which}: score {session.Member(which).Score}");
                return 0;
            }));
            return command;
        }
    }
}
