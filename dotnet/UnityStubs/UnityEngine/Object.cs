namespace UnityEngine
{
    // Stub of UnityEngine.Object (UnityCsReference 2022.3, Runtime/Export/Scripting/UnityEngineObject.bindings.cs).
    // Equals and GetHashCode are here because Unity overrides them alongside == and !=.
    public partial class Object
    {
        public override int GetHashCode() => throw new System.NotImplementedException();

        public override bool Equals(object other) => throw new System.NotImplementedException();

        public static implicit operator bool(Object exists) => throw new System.NotImplementedException();

        public static bool operator ==(Object x, Object y) => throw new System.NotImplementedException();

        public static bool operator !=(Object x, Object y) => throw new System.NotImplementedException();
    }
}
