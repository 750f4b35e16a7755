namespace UnityEngine
{
    public static class ImageConversion
    {
        public static bool LoadImage(this Texture2D tex, byte[] data) => throw new System.NotImplementedException();
    }
}
