#nullable enable
using System;
using System.Collections.Generic;
using System.Linq;
using Polimi.ShaderEvo.Core.Graph;

namespace Polimi.ShaderEvo.Core.Validation
{
    /// <summary>The graph has no cycle (Unity refuses an edge that would close one).</summary>
    public sealed class CycleRule : IValidationRule
    {
        /// <inheritdoc />
        public void Check(ValidationContext context, List<GraphDiagnostic> problems)
        {
            var next = new Dictionary<string, List<string>>(StringComparer.Ordinal);
            foreach (var edge in context.Document.Edges)
            {
                if (!next.TryGetValue(edge.Output.NodeId, out var list)) next[edge.Output.NodeId] = list = new List<string>();
                list.Add(edge.Input.NodeId);
            }
            // Iterative depth-first search: 0 unseen, 1 on the current path, 2 done.
            var state = new Dictionary<string, int>(StringComparer.Ordinal);
            foreach (var start in next.Keys.OrderBy(k => k, StringComparer.Ordinal))
            {
                if (state.ContainsKey(start)) continue;
                var path = new List<string>();
                var stack = new Stack<(string Node, int Index)>();
                stack.Push((start, 0));
                state[start] = 1;
                path.Add(start);
                while (stack.Count > 0)
                {
                    var (node, index) = stack.Pop();
                    var targets = next.TryGetValue(node, out var list) ? list : null;
                    if (targets == null || index >= targets.Count)
                    {
                        state[node] = 2;
                        path.RemoveAt(path.Count - 1);
                        continue;
                    }
                    stack.Push((node, index + 1));
                    string target = targets[index];
                    state.TryGetValue(target, out int seen);
                    if (seen == 1)
                    {
                        var cycle = path.Skip(path.IndexOf(target)).Select(id => Name(context, id));
                        problems.Add(new GraphDiagnostic(DiagnosticSeverity.Error, target, "the graph has a cycle: " + string.Join(" -> ", cycle) + " -> " + Name(context, target)));
                    }
                    else if (seen == 0)
                    {
                        state[target] = 1;
                        path.Add(target);
                        stack.Push((target, 0));
                    }
                }
            }
        }

        private static string Name(ValidationContext context, string id)
        {
            var node = context.Document.FindNode(id);
            return node == null ? id : $"{node.ShortTypeName} {id}";
        }
    }
}
