namespace UnityEngine
{
    public struct Vector3
    {
        public float x;
        public float y;
        public float z;
        public Vector3(float x, float y, float z) => throw new System.NotImplementedException();
        public float magnitude => throw new System.NotImplementedException();
        public static Vector3 operator +(Vector3 a, Vector3 b) => throw new System.NotImplementedException();
        public static Vector3 operator -(Vector3 a) => throw new System.NotImplementedException();
    }
}
