namespace UnityEngine
{
    public enum CameraClearFlags
    {
        SolidColor = 2,
    }
}
