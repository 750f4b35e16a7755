namespace UnityEngine
{
    public enum LightType
    {
        Point = 2,
    }
}
