#nullable enable
using System;
using System.Collections.Generic;
using Polimi.ShaderEvo.Core.Refine;
using Polimi.ShaderEvo.Core.Window;
using Polimi.ShaderEvo.Editor.Previews;
using UnityEngine;
using UnityEngine.UIElements;
using Object = UnityEngine.Object;

namespace Polimi.ShaderEvo.Editor.Window
{
    /// <summary>
    /// The refine strip above the grid while a refine is open: its heading, and each variant's instant picture with a
    /// "Pick" button. Variants are constant changes of one tile, so the software preview shows them at once; the
    /// pictures are made once per strip (a refine state is made anew by every action).
    /// </summary>
    internal sealed class RefineStripElement : VisualElement
    {
        private readonly Label heading = new Label();
        private readonly VisualElement variants = new VisualElement();
        private readonly Action<int> pick;
        private readonly List<Texture2D> pictures = new List<Texture2D>();
        private RefineState? shown;

        /// <summary>A strip whose "Pick" buttons call <paramref name="pick"/> with the variant number (from 1); <paramref name="toolbar"/> holds its finish and cancel buttons.</summary>
        public RefineStripElement(Action<int> pick, VisualElement toolbar)
        {
            this.pick = pick;
            AddToClassList("shaderevo-strip");
            heading.AddToClassList("shaderevo-strip-heading");
            Add(heading);
            variants.AddToClassList("shaderevo-row");
            Add(variants);
            Add(toolbar);
        }

        /// <summary>Shows the refine <paramref name="model"/> has open (pictures from <paramref name="previews"/>), or hides the strip when none is.</summary>
        public void Show(WindowModel model, TilePreviews previews)
        {
            var refine = model.Session.Refining;
            EnableInClassList("shaderevo-hidden", refine == null);
            if (refine == shown) return;
            Release();
            shown = refine;
            variants.Clear();
            if (refine == null) return;
            heading.text = model.StripText;
            var strip = model.StripVariants();
            for (int i = 0; i < strip.Count; i++)
            {
                int variant = i + 1;
                var picture = previews.Instant(strip[i]);
                pictures.Add(picture);
                var box = new VisualElement();
                box.AddToClassList("shaderevo-tile");
                var image = new Image { scaleMode = ScaleMode.ScaleToFit, image = picture };
                image.AddToClassList("shaderevo-tile-picture");
                box.Add(image);
                box.Add(new Button(() => pick(variant)) { text = variant == 1 ? (refine.Picks == 0 ? "1: the tile" : "1: best so far") : $"Pick {variant}", tooltip = "This variant is the best of the strip" });
                variants.Add(box);
            }
        }

        /// <summary>Destroys the strip's pictures (when the strip changes, and when the window closes).</summary>
        public void Release()
        {
            foreach (var picture in pictures) Object.DestroyImmediate(picture);
            pictures.Clear();
            shown = null;
        }
    }
}
