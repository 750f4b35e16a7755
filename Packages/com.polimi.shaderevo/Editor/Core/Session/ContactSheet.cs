#nullable enable
using System;
using System.Linq;
using System.Net;
using System.Text;
using Polimi.ShaderEvo.Core.Evolution;

namespace Polimi.ShaderEvo.Core.Session
{
    /// <summary>
    /// A page showing a session's population as a grid of previews, to open straight from disk in a
    /// browser (no server, no scripts): each tile has the individual's id, score, saved mark, parents
    /// and the operations that made it, and its lineage a click away. Parents still in the population
    /// link to their tiles. The images come from the host (data URIs of PNGs on the command line).
    /// </summary>
    public static class ContactSheet
    {
        /// <summary>The page for <paramref name="session"/>; <paramref name="image"/> gives each member's preview as an image URI (null for none).</summary>
        public static string Html(EvolutionSession session, Func<Individual, string?> image)
        {
            var members = session.Members.Select(m => m.Id).ToList();
            var html = new StringBuilder();
            html.Append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .Append("<title>ShaderEvo: ").Append(Encode(System.IO.Path.GetFileName(session.Folder))).Append(", step ").Append(session.Step).Append("</title>\n")
                .Append("<style>\n")
                .Append("body { font: 13px system-ui, sans-serif; background: #202124; color: #e8eaed; margin: 16px; }\n")
                .Append(".grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(200px, 1fr)); gap: 12px; }\n")
                .Append("figure { margin: 0; background: #2d2e31; border-radius: 6px; padding: 8px; }\n")
                .Append("figure:target { outline: 2px solid #8ab4f8; }\n")
                .Append("img { width: 100%; image-rendering: pixelated; border-radius: 4px; display: block; }\n")
                .Append(".none { aspect-ratio: 1; display: flex; align-items: center; justify-content: center; background: #111; }\n")
                .Append("figcaption b { font-size: 15px; } .saved { color: #fdd663; } a { color: #8ab4f8; }\n")
                .Append("ul { padding-left: 16px; margin: 4px 0; } pre { white-space: pre-wrap; font-size: 11px; }\n")
                .Append("</style>\n</head>\n<body>\n")
                .Append("<h1>").Append(Encode(System.IO.Path.GetFileName(session.Folder))).Append(": step ").Append(session.Step)
                .Append(", ").Append(members.Count).Append(" individuals</h1>\n<div class=\"grid\">\n");
            foreach (var member in session.Members)
            {
                html.Append("<figure id=\"i").Append(member.Id).Append("\">\n");
                string? uri = image(member);
                if (uri != null) html.Append("<img alt=\"preview of #").Append(member.Id).Append("\" src=\"").Append(Encode(uri)).Append("\">\n");
                else html.Append("<div class=\"none\">no preview</div>\n");
                html.Append("<figcaption><b>#").Append(member.Id).Append("</b> score ").Append(member.Score)
                    .Append(" (").Append(member.Ups).Append(" up, ").Append(member.Downs).Append(" down)");
                if (member.Saved) html.Append(" <span class=\"saved\" title=\"").Append(Encode(string.Join(", ", member.SavedTo))).Append("\">★ saved</span>");
                html.Append("<br>");
                if (member.Parents.Count == 0) html.Append("no parents");
                else
                {
                    html.Append("parents ");
                    html.Append(string.Join(", ", member.Parents.Select(p => members.Contains(p) ? $"<a href=\"#i{p}\">#{p}</a>" : $"#{p}")));
                }
                html.Append(", born in step ").Append(member.Born).Append("\n<details><summary>operations</summary><ul>\n");
                foreach (var operation in member.Operations) html.Append("<li>").Append(Encode(operation)).Append("</li>\n");
                html.Append("</ul></details>\n<details><summary>lineage</summary><pre>")
                    .Append(Encode(LineageTree.Render(session.Records, members, member.Id))).Append("</pre></details>\n</figcaption>\n</figure>\n");
            }
            html.Append("</div>\n</body>\n</html>\n");
            return html.ToString();
        }

        private static string Encode(string text) => WebUtility.HtmlEncode(text);
    }
}
