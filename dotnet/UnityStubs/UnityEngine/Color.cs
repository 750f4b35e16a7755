namespace UnityEngine
{
    public struct Color
    {
        public float r;
        public float g;
        public float b;
        public float a;
        public Color(float r, float g, float b, float a) => throw new System.NotImplementedException();
        public static Color white => throw new System.NotImplementedException();
        public static Color black => throw new System.NotImplementedException();
        public Color gamma => throw new System.NotImplementedException();
    }
}
