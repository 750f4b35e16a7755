namespace UnityEngine
{
    public class Debug
    {
        public static void LogWarning(object message) => throw new System.NotImplementedException();
    }
}
