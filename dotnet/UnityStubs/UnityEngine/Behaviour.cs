namespace UnityEngine
{
    // Stub of UnityEngine.Behaviour (UnityCsReference 2022.3, Runtime/Export/Scripting/Behaviour.bindings.cs).
    public class Behaviour : Component
    {
    }
}
