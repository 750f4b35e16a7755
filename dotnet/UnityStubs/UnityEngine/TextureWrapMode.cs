namespace UnityEngine
{
    public enum TextureWrapMode
    {
        Clamp = 1,
    }
}
