#nullable enable
using System.Text;

namespace Polimi.ShaderEvo.Core.Json
{
    /// <summary>
    /// Prints JSON in the layout of Unity's pretty printer (EditorJsonUtility): four spaces per
    /// level, <c>"key": value</c>, one element per line, <c>[]</c> for empty arrays. Parts that are
    /// unchanged since parsing, at the depth and with the line endings they were parsed with, are
    /// copied from their original text instead, which is what makes round trips byte-identical.
    /// </summary>
    public static class JsonPrinter
    {
        /// <summary>Prints <paramref name="node"/> as if it started on a line indented <paramref name="depth"/> levels.</summary>
        public static string Print(JsonNode node, int depth, string newline)
        {
            var builder = new StringBuilder();
            Append(builder, node, depth, newline);
            return builder.ToString();
        }

        /// <summary>Appends <paramref name="node"/> to <paramref name="builder"/>; see <see cref="Print"/>.</summary>
        public static void Append(StringBuilder builder, JsonNode node, int depth, string newline)
        {
            if (CanCopy(node, depth, newline))
            {
                builder.Append(node.Source!.Text, node.RawStart, node.RawLength);
                return;
            }
            switch (node)
            {
                case JsonObject obj:
                    AppendObject(builder, obj, depth, newline);
                    break;
                case JsonArray array:
                    AppendArray(builder, array, depth, newline);
                    break;
                case JsonString str:
                    JsonStringEscaper.AppendQuoted(builder, str.Value);
                    break;
                case JsonNumber number:
                    builder.Append(number.Lexeme);
                    break;
                case JsonLiteral literal:
                    builder.Append(literal.Text);
                    break;
            }
        }

        private static bool CanCopy(JsonNode node, int depth, string newline)
        {
            if (node.IsChanged || node.Source == null) return false;
            if (node.Kind != JsonKind.Object && node.Kind != JsonKind.Array) return true;
            // A container's text holds indentation and line breaks: valid only where it was parsed.
            return node.SourceDepth == depth && UsesNewline(node, newline);
        }

        private static bool UsesNewline(JsonNode node, string newline)
        {
            string text = node.Source!.Text;
            int lf = text.IndexOf('\n', node.RawStart, node.RawLength);
            if (lf < 0) return true;
            bool crlf = lf > 0 && text[lf - 1] == '\r';
            return crlf == (newline == "\r\n");
        }

        private static void AppendObject(StringBuilder builder, JsonObject obj, int depth, string newline)
        {
            if (obj.Count == 0)
            {
                builder.Append("{}");
                return;
            }
            builder.Append('{').Append(newline);
            var members = obj.Members;
            for (int i = 0; i < members.Count; i++)
            {
                Indent(builder, depth + 1);
                JsonStringEscaper.AppendQuoted(builder, members[i].Key);
                builder.Append(": ");
                Append(builder, members[i].Value, depth + 1, newline);
                if (i + 1 < members.Count) builder.Append(',');
                builder.Append(newline);
            }
            Indent(builder, depth);
            builder.Append('}');
        }

        private static void AppendArray(StringBuilder builder, JsonArray array, int depth, string newline)
        {
            if (array.Count == 0)
            {
                builder.Append("[]");
                return;
            }
            builder.Append('[').Append(newline);
            var items = array.Items;
            for (int i = 0; i < items.Count; i++)
            {
                Indent(builder, depth + 1);
                Append(builder, items[i], depth + 1, newline);
                if (i + 1 < items.Count) builder.Append(',');
                builder.Append(newline);
            }
            Indent(builder, depth);
            builder.Append(']');
        }

        private static void Indent(StringBuilder builder, int depth) => builder.Append(' ', depth * 4);
    }
}
