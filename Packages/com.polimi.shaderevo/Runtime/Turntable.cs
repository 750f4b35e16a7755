using UnityEngine;

namespace Polimi.ShaderEvo.Runtime
{
    /// <summary>Turns its transform about its up axis at a steady speed, to show a material from every side in play mode.</summary>
    /// <remarks>
    /// Not [ExecuteAlways] on purpose: turning in edit mode would keep changing the object's saved
    /// rotation, and the sample scene with it.
    /// </remarks>
    [AddComponentMenu("ShaderEvo/Turntable")]
    public sealed class Turntable : MonoBehaviour
    {
        [SerializeField, Tooltip("Degrees per second; negative turns the other way.")]
        private float degreesPerSecond = 30;

        private void Update() => transform.Rotate(0, degreesPerSecond * Time.deltaTime, 0);
    }
}
