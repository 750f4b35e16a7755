namespace UnityEditor
{
    [System.Flags]
    public enum ImportAssetOptions
    {
        ForceSynchronousImport = 8,
    }
}
