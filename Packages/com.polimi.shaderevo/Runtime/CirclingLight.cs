using UnityEngine;

namespace Polimi.ShaderEvo.Runtime
{
    /// <summary>
    /// Moves its transform on a horizontal circle around a target (or a fixed point when there is none),
    /// as the editor window's Dark Room preview moves its point light: put it on a light.
    /// </summary>
    /// <remarks>
    /// It moves in play mode only: moving in edit mode would change the saved scene (or an open
    /// prefab) every frame. The sample scenes save the light where play mode starts it.
    /// </remarks>
    [AddComponentMenu("ShaderEvo/Circling Light")]
    public sealed class CirclingLight : MonoBehaviour
    {
        [SerializeField, Tooltip("The transform to circle around. When empty, the light circles the Centre point.")]
        private Transform target = null; // assigned by Unity's serializer; the initialiser only quiets CS0649

        [SerializeField, Tooltip("The point to circle around when there is no Target, in world space.")]
        private Vector3 centre = default;

        [SerializeField, Tooltip("The circle's radius, in metres.")]
        private float radius = 0.9f;

        [SerializeField, Tooltip("How far above the target (or centre) the circle lies, in metres.")]
        private float height = 0.3f;

        [SerializeField, Tooltip("Seconds per turn (positive). The default, 2π, is the editor preview's: one turn per 2π seconds of preview time.")]
        private float period = 2 * Mathf.PI;

        private void Update()
        {
            // Angle 0 is on the +X side and the light turns towards +Z, as in the editor preview; the
            // period is floored so that a zero typed in the inspector does not send the light to NaN.
            float angle = 2 * Mathf.PI * Time.time / Mathf.Max(period, 0.001f);
            transform.position = (target != null ? target.position : centre) + new Vector3(Mathf.Cos(angle) * radius, height, Mathf.Sin(angle) * radius);
        }
    }
}
