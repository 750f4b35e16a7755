namespace UnityEngine
{
    public enum ScaleMode
    {
        ScaleToFit = 1,
    }
}
