namespace UnityEngine
{
    public struct Matrix4x4
    {
        public static Matrix4x4 identity => throw new System.NotImplementedException();
    }
}
