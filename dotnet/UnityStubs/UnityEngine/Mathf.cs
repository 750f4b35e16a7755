namespace UnityEngine
{
    public struct Mathf
    {
        public const float PI = (float)System.Math.PI;

        public static float Sin(float f) => throw new System.NotImplementedException();

        public static float Cos(float f) => throw new System.NotImplementedException();

        public static float Max(float a, float b) => throw new System.NotImplementedException();
    }
}
