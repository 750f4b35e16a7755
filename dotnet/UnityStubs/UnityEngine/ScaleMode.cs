namespace UnityEngine
{
    public enum ScaleMode
    {
        ScaleToFit = 2,
    }
}
