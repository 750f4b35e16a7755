#nullable enable
using System;
using System.Linq;
using Polimi.ShaderEvo.Core.Evolution;
using Polimi.ShaderEvo.Core.Window;
using UnityEngine;
using UnityEngine.UIElements;

namespace Polimi.ShaderEvo.Editor.Window
{
    /// <summary>
    /// One individual in the grid: its preview, thumbs up and down with its score, a select toggle, a
    /// saved mark, its preview state, "Refine" and "More like this" buttons, and a tooltip with its operations
    /// and parents. Clicking the picture selects it too.
    /// </summary>
    internal sealed class TileElement : VisualElement
    {
        private readonly Image picture = new Image { scaleMode = ScaleMode.ScaleToFit };
        private readonly Label title = new Label();
        private readonly Label score = new Label();
        private readonly Label badge = new Label();
        private readonly Toggle select = new Toggle();
        private readonly Button like;
        private readonly Button refine;

        /// <summary>The tile of member <paramref name="id"/>; its controls call back with the id (<paramref name="refine"/> opens a refine of its constants).</summary>
        public TileElement(int id, Action<int> toggleSelection, Action<int, Vote> rate, Action<int> moreLikeThis, Action<int> refine)
        {
            Id = id;
            AddToClassList("shaderevo-tile");
            picture.AddToClassList("shaderevo-tile-picture");
            picture.RegisterCallback<ClickEvent>(_ => toggleSelection(id));
            Add(picture);
            var header = new VisualElement();
            header.AddToClassList("shaderevo-tile-row");
            select.RegisterValueChangedCallback(_ => toggleSelection(id));
            header.Add(select);
            header.Add(title);
            header.Add(badge);
            Add(header);
            var votes = new VisualElement();
            votes.AddToClassList("shaderevo-tile-row");
            // Plain ASCII: the editor's font has no glyph for every arrow and star.
            votes.Add(new Button(() => rate(id, Vote.Up)) { text = "+", tooltip = "Thumbs up" });
            votes.Add(score);
            votes.Add(new Button(() => rate(id, Vote.Down)) { text = "-", tooltip = "Thumbs down" });
            votes.Add(new Button(() => rate(id, Vote.Clear)) { text = "x", tooltip = "Clear this individual's votes" });
            this.refine = new Button(() => refine(id)) { text = "Refine", tooltip = "Refine this individual's constants: pick the best of a strip of variants, round after round" };
            votes.Add(this.refine);
            Add(votes);
            like = new Button(() => moreLikeThis(id)) { text = "More like this", tooltip = "Breed every new tile of the next step from this one alone (mutated copies, no crossover)" };
            Add(like);
        }

        /// <summary>The member shown.</summary>
        public int Id { get; }

        /// <summary>Shows <paramref name="preview"/> as the picture (all a moving light changes).</summary>
        public void ShowPicture(Texture preview)
        {
            if (picture.image != preview) picture.image = preview;
            // A GPU picture is the tile's render texture, drawn into again for a moving light: the same object, new pixels.
            else picture.MarkDirtyRepaint();
        }

        /// <summary>Shows the member as <paramref name="model"/> has it, with <paramref name="preview"/> as its picture.</summary>
        public void Show(WindowModel model, Texture preview)
        {
            var member = model.Session.Member(Id);
            var (state, _) = model.Tile(Id);
            bool selected = model.Selection.Contains(Id);
            ShowPicture(preview);
            title.text = $"#{Id}" + (member.Saved ? "  (saved)" : "");
            score.text = member.Score.ToString(System.Globalization.CultureInfo.InvariantCulture);
            badge.text = state switch
            {
                TileState.Queued => "instant",
                TileState.Compiling => "compiling...",
                TileState.Error => "shader errors",
                TileState.Replaced => "replaced",
                _ => "",
            };
            like.SetEnabled(model.IsEnabled(WindowAction.MoreLikeThis));
            refine.SetEnabled(model.CanRefine);
            select.SetValueWithoutNotify(selected);
            EnableInClassList("shaderevo-tile-selected", selected);
            EnableInClassList("shaderevo-tile-error", state == TileState.Error);
            tooltip = model.Tooltip(Id);
        }
    }
}
