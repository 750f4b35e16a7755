namespace UnityEngine
{
    public enum FilterMode
    {
        Point = 0,
    }
}
