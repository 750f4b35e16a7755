namespace UnityEngine
{
    public class Texture : Object
    {
        protected Texture() => throw new System.NotImplementedException();
        public virtual int width { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public virtual int height { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public FilterMode filterMode { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
        public TextureWrapMode wrapMode { get => throw new System.NotImplementedException(); set => throw new System.NotImplementedException(); }
    }
}
