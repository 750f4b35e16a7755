namespace UnityEngine
{
    // Stub of UnityEngine.Transform (UnityCsReference 2022.3, Runtime/Transform/ScriptBindings/Transform.bindings.cs).
    // Unity's Transform is also IEnumerable (its children); the stubs leave out interfaces nothing here uses.
    public partial class Transform : Component
    {
        protected Transform() { }

        public Vector3 position
        {
            get => throw new System.NotImplementedException();
            set => throw new System.NotImplementedException();
        }

        public void Rotate(float xAngle, float yAngle, float zAngle) => throw new System.NotImplementedException();
    }
}
