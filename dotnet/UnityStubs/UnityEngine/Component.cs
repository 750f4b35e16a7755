namespace UnityEngine
{
    // Stub of UnityEngine.Component (UnityCsReference 2022.3, Runtime/Export/Scripting/Component.bindings.cs).
    public partial class Component : UnityEngine.Object
    {
        public Transform transform => throw new System.NotImplementedException();
    }
}
