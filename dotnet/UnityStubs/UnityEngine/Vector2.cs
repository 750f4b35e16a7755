namespace UnityEngine
{
    public struct Vector2
    {
        public float x;
        public float y;
        public Vector2(float x, float y) => throw new System.NotImplementedException();
    }
}
