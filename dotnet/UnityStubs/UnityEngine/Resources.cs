namespace UnityEngine
{
    public sealed class Resources
    {
        public static T GetBuiltinResource<T>(string path) where T : Object => throw new System.NotImplementedException();
    }
}
