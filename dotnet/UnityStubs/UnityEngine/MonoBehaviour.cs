namespace UnityEngine
{
    // Stub of UnityEngine.MonoBehaviour (UnityCsReference 2022.3, Runtime/Export/Scripting/MonoBehaviour.bindings.cs).
    public class MonoBehaviour : Behaviour
    {
    }
}
