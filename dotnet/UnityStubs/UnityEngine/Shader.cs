namespace UnityEngine
{
    public sealed class Shader : Object
    {
        public bool isSupported => throw new System.NotImplementedException();
        private Shader() => throw new System.NotImplementedException();
    }
}
