namespace UnityEngine
{
    public class Time
    {
        public static float time => throw new System.NotImplementedException();

        public static float deltaTime => throw new System.NotImplementedException();
    }
}
