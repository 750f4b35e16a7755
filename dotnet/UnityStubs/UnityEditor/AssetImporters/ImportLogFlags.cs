namespace UnityEditor.AssetImporters
{
    [System.Flags]
    public enum ImportLogFlags
    {
        Error = 64,
    }
}
