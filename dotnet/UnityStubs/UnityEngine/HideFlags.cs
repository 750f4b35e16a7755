namespace UnityEngine
{
    [System.Flags]
    public enum HideFlags
    {
        HideAndDontSave = 61,
    }
}
