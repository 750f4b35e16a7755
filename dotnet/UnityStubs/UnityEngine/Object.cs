namespace UnityEngine
{
    public class Object
    {
        public string name { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public HideFlags hideFlags { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public static void DestroyImmediate(Object obj) => throw new System.NotImplementedException();
        public override bool Equals(object other) => throw new System.NotImplementedException();
        public override int GetHashCode() => throw new System.NotImplementedException();
        public static bool operator ==(Object x, Object y) => throw new System.NotImplementedException();
        public static bool operator !=(Object x, Object y) => throw new System.NotImplementedException();
        public static implicit operator bool(Object exists) => throw new System.NotImplementedException();
    }
}
