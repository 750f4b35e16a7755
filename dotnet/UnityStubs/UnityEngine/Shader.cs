namespace UnityEngine
{
    public sealed class Shader : Object
    {
    }
}
