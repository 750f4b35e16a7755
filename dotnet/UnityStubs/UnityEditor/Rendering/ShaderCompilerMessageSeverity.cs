namespace UnityEditor.Rendering
{
    public enum ShaderCompilerMessageSeverity
    {
        Error = 0,
    }
}
