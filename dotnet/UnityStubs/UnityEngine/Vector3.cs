namespace UnityEngine
{
    // Stub of UnityEngine.Vector3 (UnityCsReference 2022.3, Runtime/Export/Math/Vector3.cs).
    public partial struct Vector3
    {
        public float x;
        public float y;
        public float z;

        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }

        public static Vector3 operator +(Vector3 a, Vector3 b) => throw new System.NotImplementedException();
    }
}
