namespace UnityEngine
{
    public struct Quaternion
    {
        public static Quaternion LookRotation(Vector3 forward) => throw new System.NotImplementedException();
    }
}
