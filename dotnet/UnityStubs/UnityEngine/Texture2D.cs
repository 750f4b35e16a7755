namespace UnityEngine
{
    public sealed class Texture2D : Texture
    {
        public Texture2D(int width, int height, TextureFormat textureFormat, bool mipChain) => throw new System.NotImplementedException();
        public Texture2D(int width, int height, TextureFormat textureFormat, bool mipChain, bool linear) => throw new System.NotImplementedException();
        public Color32[] GetPixels32() => throw new System.NotImplementedException();
        public void SetPixels(Color[] colors) => throw new System.NotImplementedException();
        public void LoadRawTextureData(byte[] data) => throw new System.NotImplementedException();
        public void Apply() => throw new System.NotImplementedException();
    }
}
