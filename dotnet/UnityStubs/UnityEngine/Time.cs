namespace UnityEngine
{
    // Stub of UnityEngine.Time (UnityCsReference 2022.3, Runtime/Export/Time/Time.bindings.cs).
    public class Time
    {
        public static float time => throw new System.NotImplementedException();

        public static float deltaTime => throw new System.NotImplementedException();
    }
}
