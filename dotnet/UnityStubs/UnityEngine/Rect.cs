namespace UnityEngine
{
    public struct Rect
    {
        public Rect(float x, float y, float width, float height) => throw new System.NotImplementedException();
    }
}
