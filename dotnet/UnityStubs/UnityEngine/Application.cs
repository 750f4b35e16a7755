namespace UnityEngine
{
    public class Application
    {
        public static string dataPath => throw new System.NotImplementedException();
    }
}
