#nullable enable
namespace Polimi.ShaderEvo.Core.Preference
{
    /// <summary>Whether a session pre-screens its offspring, and how confident its preference model is now: what the window and <c>shaderevo list</c> show.</summary>
    public sealed class ScreeningStatus
    {
        /// <summary>Screening <paramref name="candidates"/> per offspring (null: off), with the model's <paramref name="confidence"/> (null when off).</summary>
        public ScreeningStatus(int? candidates, ModelConfidence? confidence)
        {
            Candidates = candidates;
            Confidence = confidence;
        }

        /// <summary>Candidates bred per offspring wanted; null when screening is off.</summary>
        public int? Candidates { get; }

        /// <summary>The model's confidence now; null when screening is off.</summary>
        public ModelConfidence? Confidence { get; }

        /// <summary>Whether screening is on (the model may still be too unsure to screen the next step: <see cref="ModelConfidence.Open"/>).</summary>
        public bool On => Candidates != null;

        /// <summary>One line: <c>screening off</c>, or the candidates per offspring and the model's confidence.</summary>
        public override string ToString() => Candidates is int k ? $"screening {k} candidates per offspring: {Confidence}" : "screening off";
    }
}
