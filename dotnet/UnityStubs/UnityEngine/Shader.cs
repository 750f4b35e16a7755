namespace UnityEngine
{
    public sealed class Shader : Object
    {
        private Shader() => throw new System.NotImplementedException();
    }
}
