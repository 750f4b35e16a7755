using UnityEditor.Rendering;

namespace UnityEditor
{
    public struct ShaderMessage
    {
        public string message { get => throw new System.NotImplementedException(); }
        public string file { get => throw new System.NotImplementedException(); }
        public int line { get => throw new System.NotImplementedException(); }
        public ShaderCompilerMessageSeverity severity { get => throw new System.NotImplementedException(); }
    }
}
